cmake_minimum_required(VERSION 3.16)
project(vbix VERSION 0.1.0 LANGUAGES C)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(VBIX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VBIX_WERROR "Treat warnings as errors" OFF)

add_compile_options(-Wall -Wextra)
if(VBIX_WERROR)
  add_compile_options(-Werror)
endif()
if(VBIX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# link-time optimisation outside Debug: the solver's step calls into the
# shape table and the kinematics in other files (bench/bench.c: ~5 %)
if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
  include(CheckIPOSupported)
  check_ipo_supported(RESULT VBIX_IPO OUTPUT VBIX_IPO_WHY LANGUAGES C)
  if(VBIX_IPO)
    set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
    # fat objects: the test programs (tests/CMakeLists.txt) link the
    # libraries' ordinary code instead of each redoing the whole link-time
    # optimisation (the build's longest part); vbix and the bench keep LTO
    if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
      add_compile_options(-ffat-lto-objects)
    endif()
  endif()
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
set(CURSES_NEED_NCURSES TRUE)
set(CURSES_NEED_WIDE TRUE) # ncursesw: line drawing in UTF-8 locales
find_package(Curses REQUIRED)
find_package(Threads REQUIRED)

# Layers, each only looking down: engine <- output <- lua <- cli, tui.
add_subdirectory(src/engine)
add_subdirectory(src/output)
add_subdirectory(src/lua)
add_subdirectory(src/cli)
add_subdirectory(tui)

add_executable(vbix_bench bench/bench.c)
target_link_libraries(vbix_bench PRIVATE vbix_engine)

enable_testing()
add_subdirectory(tests)
