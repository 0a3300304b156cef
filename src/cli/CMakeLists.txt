# The command line: one file per command family; main.c dispatches, and
# `vbix tui` hands over to the explorer (tui/).
add_library(vbix_cli STATIC
  cli.c
  cli_modes.c
  cli_run.c
  cli_sweep.c
  cli_merge.c
  cli_stats.c
  cli_params.c
  cli_plot.c
  cli_script.c
  cli_road.c
  cli_driveby.c
  cli_frf.c
  cli_design.c
)
target_include_directories(vbix_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vbix_cli PUBLIC vbix_lua vbix_output vbix_engine)

add_executable(vbix main.c)
target_link_libraries(vbix PRIVATE vbix_tui vbix_cli vbix_lua vbix_output vbix_engine)
set_target_properties(vbix PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
