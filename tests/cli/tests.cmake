# Command-line tests: bad input (exit codes and messages) and output shape.
add_test(NAME cli_bad_input COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/bad_input.sh $<TARGET_FILE:vbix>)
add_test(NAME cli_outputs COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/outputs.sh $<TARGET_FILE:vbix>)
add_test(NAME cli_writes COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/writes.sh $<TARGET_FILE:vbix>)
add_test(NAME cli_road COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/road.sh $<TARGET_FILE:vbix>)
add_test(NAME cli_stats COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/stats.sh $<TARGET_FILE:vbix>)
add_test(NAME cli_shards COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/shards.sh $<TARGET_FILE:vbix>)
add_test(NAME cli_driveby COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/driveby.sh $<TARGET_FILE:vbix>)
add_test(NAME cli_design COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/design.sh $<TARGET_FILE:vbix>)
