# A real single-node Slurm (munged, slurmctld, slurmd) started by the test:
# a job-array sweep merged and compared with the sweep run directly.
add_test(NAME slurm_array COMMAND bash ${CMAKE_CURRENT_LIST_DIR}/slurm.sh $<TARGET_FILE:vbix> ${CMAKE_SOURCE_DIR})
set_tests_properties(slurm_array PROPERTIES TIMEOUT 300)
