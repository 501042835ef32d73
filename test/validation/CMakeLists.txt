tradeoff_test(confidence_interval_test confidence_interval_test.cpp tradeoff_validation)
tradeoff_test(closed_loop_robot_test closed_loop_robot_test.cpp tradeoff_validation)
tradeoff_test(design_comparison_test design_comparison_test.cpp tradeoff_validation)
tradeoff_test(figures_test figures_test.cpp tradeoff_validation)
tradeoff_test(run_command_test run_command_test.cpp tradeoff_validation)
tradeoff_test(design_points_test design_points_test.cpp tradeoff_validation)
# scripts/fidelity.sh, as `make fidelity` runs it, on a small run of tiny.
add_test(NAME fidelity_script
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fidelity_script_test.sh $<TARGET_FILE:tradeoff> ${PROJECT_SOURCE_DIR})
set_tests_properties(fidelity_script PROPERTIES TIMEOUT 300)
tradeoff_test(modules_closed_loop_test modules_closed_loop_test.cpp tradeoff_validation)
tradeoff_test(delivery_rover_test delivery_rover_test.cpp tradeoff_validation)
