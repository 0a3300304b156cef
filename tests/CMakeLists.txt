# Engine and CLI tests (tests/test_*.c are plain C programs that print
# "N passed, M failed" and exit non-zero on any failure).
set(VBIX_BIN $<TARGET_FILE:vbix>)
# linked without LTO from the libraries' fat objects (CMakeLists.txt): the
# program under test is vbix itself for the CLI, Lua and explorer suites
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
if(VBIX_IPO AND CMAKE_C_COMPILER_ID STREQUAL "GNU")
  add_link_options(-fno-lto) # else the linker plugin still redoes LTO
endif()

file(GLOB VBIX_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.c)
foreach(src ${VBIX_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} check.c)
  target_link_libraries(${name} PRIVATE vbix_engine_internal)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "VBIX=$<TARGET_FILE:vbix>;VBIX_SOURCE=${CMAKE_SOURCE_DIR}")
endforeach()

# Front-end suites add themselves here.
foreach(part cli lua tui slurm)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/tests.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${part}/tests.cmake)
  endif()
endforeach()
