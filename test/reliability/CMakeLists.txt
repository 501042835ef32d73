# Reliability: the bad-input corpus of test/bad-inputs/ through the built `tradeoff`; atomic
# outputs under interruption (SIGINT/SIGTERM/SIGKILL), concurrent writers and output-directory
# reuse; the environment refusing (no space, no inodes, limits); the memory cap; hostile scenarios
# and input text reaching the writers; figures for any output path.
tradeoff_test(bad_inputs_test bad_inputs_test.cpp tradeoff_driver yaml-cpp)
tradeoff_test(atomic_outputs_test atomic_outputs_test.cpp tradeoff_common)
tradeoff_test(environment_errors_test environment_errors_test.cpp tradeoff_common)
tradeoff_test(memory_cap_test memory_cap_test.cpp tradeoff_common)
tradeoff_test(hostile_inputs_test hostile_inputs_test.cpp tradeoff_validation tradeoff_exporters)
tradeoff_test(figure_paths_test figure_paths_test.cpp tradeoff_common)
foreach(t bad_inputs_test atomic_outputs_test environment_errors_test memory_cap_test figure_paths_test)
  add_dependencies(${t} tradeoff)
endforeach()
tradeoff_test(integer_fields_test integer_fields_test.cpp tradeoff_validation tradeoff_exporters tradeoff_solver
  tradeoff_abstraction nlohmann_json::nlohmann_json)
add_dependencies(integer_fields_test tradeoff)
