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
  endif()
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(LUA REQUIRED IMPORTED_TARGET lua5.4)
set(CURSES_NEED_NCURSES TRUE)
set(CURSES_NEED_WIDE TRUE) # ncursesw: line drawing in UTF-8 locales
find_package(Curses REQUIRED)
find_package(Threads REQUIRED)

# The engine: physics only, no I/O, no curses or Lua.
add_library(vbix_engine STATIC
  src/status.c
  src/units.c
  src/params.c
  src/crack.c
  src/modes.c
  src/tmd.c
  src/vehicle.c
  src/model.c
  src/solver.c
  src/history.c
  src/run.c
  src/sweep.c
)
target_include_directories(vbix_engine PUBLIC src)
# the time-stepping loops gain ~15 % from -O3 (bench/bench.c); -fopenmp-simd
# lets the reductions marked `omp simd` vectorise (no OpenMP runtime)
target_compile_options(vbix_engine PRIVATE -fopenmp-simd)
if(NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
  target_compile_options(vbix_engine PRIVATE -O3)
endif()
target_link_libraries(vbix_engine PUBLIC m Threads::Threads)

# Front-end pieces shared by the CLI, the TUI and the Lua layer.
add_library(vbix_front STATIC
  src/report.c
  src/sandbox.c
  src/preset.c
  src/gnuplot.c
  src/cli.c
  src/cli_plot.c
  src/cli_script.c
  src/lua_api.c
)
target_include_directories(vbix_front PUBLIC src)
target_compile_definitions(vbix_front PRIVATE
  VBIX_PRESET_DIR="${CMAKE_CURRENT_SOURCE_DIR}/presets"
  VBIX_SCRIPT_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scripts")
target_link_libraries(vbix_front PUBLIC vbix_engine PkgConfig::LUA)

file(GLOB VBIX_TUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tui/*.c)
add_library(vbix_tui STATIC ${VBIX_TUI_SOURCES})
target_include_directories(vbix_tui PUBLIC tui ${CURSES_INCLUDE_DIRS})
target_link_libraries(vbix_tui PUBLIC vbix_front ${CURSES_LIBRARIES})

add_executable(vbix src/main.c)
target_link_libraries(vbix PRIVATE vbix_tui vbix_front vbix_engine)

add_executable(vbix_bench bench/bench.c)
target_link_libraries(vbix_bench PRIVATE vbix_engine)

enable_testing()
add_subdirectory(tests)
