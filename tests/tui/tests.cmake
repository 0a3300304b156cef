# The explorer's tests (issue 3): unit tests without a terminal, the gnuplot
# module, `vbix plot`, and end-to-end runs of the TUI through tmux, with and
# without gnuplot on PATH. Scripts exit 77 (skipped) when tmux or gnuplot is
# missing, but fail when the environment variable CI is set (lib.sh's need;
# tui_need checks that).
set(VBIX_TUI_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/tui)

foreach(name test_tui test_tui_scenario test_gnuplot test_tui_views)
  add_executable(${name} ${VBIX_TUI_TESTS}/${name}.c ${CMAKE_CURRENT_SOURCE_DIR}/check.c)
  target_link_libraries(${name} PRIVATE vbix_tui)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tui)
  add_test(NAME tui_${name} COMMAND ${name})
endforeach()

add_test(NAME tui_cli_plot COMMAND bash ${VBIX_TUI_TESTS}/cli_plot.sh $<TARGET_FILE:vbix>)
add_test(NAME tui_smoke COMMAND bash ${VBIX_TUI_TESTS}/smoke.sh $<TARGET_FILE:vbix>)
add_test(NAME tui_e2e COMMAND bash ${VBIX_TUI_TESTS}/e2e.sh $<TARGET_FILE:vbix> gnuplot)
add_test(NAME tui_e2e_no_gnuplot COMMAND bash ${VBIX_TUI_TESTS}/e2e.sh $<TARGET_FILE:vbix> none)
add_test(NAME tui_exports COMMAND bash ${VBIX_TUI_TESTS}/exports.sh $<TARGET_FILE:vbix>)
add_test(NAME tui_need COMMAND bash ${VBIX_TUI_TESTS}/need.sh)
add_test(NAME tui_issue9 COMMAND bash ${VBIX_TUI_TESTS}/issue9.sh $<TARGET_FILE:vbix>)
add_test(NAME tui_slow_gnuplot COMMAND bash ${VBIX_TUI_TESTS}/slow_gnuplot.sh $<TARGET_FILE:vbix>)
add_test(NAME tui_trace COMMAND bash ${VBIX_TUI_TESTS}/trace.sh $<TARGET_FILE:vbix>)
add_test(NAME tui_views COMMAND bash ${VBIX_TUI_TESTS}/views.sh $<TARGET_FILE:vbix>)
set_tests_properties(tui_cli_plot tui_smoke tui_e2e tui_e2e_no_gnuplot tui_slow_gnuplot tui_exports tui_need tui_issue9 tui_trace tui_views PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 180)
# the 2 km/h case computes for a while under the sanitizers
set_tests_properties(tui_exports PROPERTIES TIMEOUT 400)
# so does the robust TMD design (hundreds of passages) that views.sh waits for
if(VBIX_SANITIZE)
  set_tests_properties(tui_views PROPERTIES TIMEOUT 900 ENVIRONMENT "VBIX_TEST_SLOW_S=400")
endif()
add_test(NAME tui_scenario_headings COMMAND bash ${VBIX_TUI_TESTS}/scenario_headings.sh $<TARGET_FILE:vbix>)
set_tests_properties(tui_scenario_headings PROPERTIES TIMEOUT 180)
