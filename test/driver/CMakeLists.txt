# Driver tests: parsers on real PRISM / PRISM-games output (test/data/prism/), process faults
# with stand-in executables, and integration runs of the real programs when they are found.
tradeoff_test(prism_log_test prism_log_test.cpp tradeoff_driver)
tradeoff_test(prism_results_test prism_results_test.cpp tradeoff_driver)
tradeoff_test(prism_explicit_files_test prism_explicit_files_test.cpp tradeoff_driver)
tradeoff_test(process_runner_test process_runner_test.cpp tradeoff_driver)
tradeoff_test(prism_installation_test prism_installation_test.cpp tradeoff_driver)
