tradeoff_test(sweep_spec_test sweep_spec_test.cpp tradeoff_sweep)
tradeoff_test(sweep_summary_test sweep_summary_test.cpp tradeoff_sweep)
tradeoff_test(sweep_cli_test sweep_cli_test.cpp tradeoff_sweep nlohmann_json::nlohmann_json)
# The sweep through a real single-node Slurm (scripts/slurm-test-cluster.sh), compared byte for
# byte with the local engine. Exit 77 is a skip: no Slurm here, or the cluster cannot start.
add_test(NAME sweep_slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:tradeoff> ${PROJECT_SOURCE_DIR})
set_tests_properties(sweep_slurm PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
