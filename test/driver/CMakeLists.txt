# Driver tests: parsers on real PRISM / PRISM-games output (test/data/prism/), process faults
# with stand-in executables, and integration runs of the real programs when they are found.
tradeoff_test(prism_log_test prism_log_test.cpp tradeoff_driver)
tradeoff_test(prism_results_test prism_results_test.cpp tradeoff_driver)
tradeoff_test(prism_explicit_files_test prism_explicit_files_test.cpp tradeoff_driver)
tradeoff_test(process_runner_test process_runner_test.cpp tradeoff_driver)
tradeoff_test(prism_installation_test prism_installation_test.cpp tradeoff_driver)
tradeoff_test(prism_integration_test prism_integration_test.cpp tradeoff_driver)
tradeoff_test(prism_strategy_test prism_strategy_test.cpp tradeoff_driver)
# (target renamed: test/exporters has a prism_run_test)
tradeoff_test(driver_prism_run_test prism_run_test.cpp tradeoff_driver)
tradeoff_test(prism_properties_test prism_properties_test.cpp tradeoff_driver)
tradeoff_test(crosscheck_test crosscheck_test.cpp tradeoff_driver)
tradeoff_test(prism_pareto_files_test prism_pareto_files_test.cpp tradeoff_driver)
