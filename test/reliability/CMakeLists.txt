# Reliability: the bad-input corpus of test/bad-inputs/ through the built `tradeoff`, and atomic
# outputs under interruption (SIGINT/SIGTERM) and output-directory reuse.
tradeoff_test(bad_inputs_test bad_inputs_test.cpp tradeoff_driver yaml-cpp)
tradeoff_test(atomic_outputs_test atomic_outputs_test.cpp tradeoff_common)
foreach(t bad_inputs_test atomic_outputs_test)
  add_dependencies(${t} tradeoff)
endforeach()
