# What every front-end shares, below all of them: the JSON/CSV/TSV writers,
# the plot model and the gnuplot child process. Engine only; no Lua, no curses.
add_library(vbix_output STATIC
  report.c
  report_stats.c
  report_driveby.c
  report_design.c
  outfile.c
  json.c
  sweep_jsonl.c
  plot.c
  gp_proc.c
  gp_script.c
)
target_include_directories(vbix_output PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vbix_output PUBLIC vbix_engine)
