tradeoff_test(triangular_mdp_test triangular_mdp_test.cpp tradeoff_abstraction)
tradeoff_test(kalman_filter_test kalman_filter_test.cpp tradeoff_abstraction)
tradeoff_test(measurement_model_test measurement_model_test.cpp tradeoff_abstraction)
tradeoff_test(resampling_test resampling_test.cpp tradeoff_abstraction)
tradeoff_test(geometry_test geometry_test.cpp tradeoff_abstraction)
tradeoff_test(scenario_loader_test scenario_loader_test.cpp tradeoff_abstraction)
tradeoff_test(mdp_builder_test mdp_builder_test.cpp tradeoff_abstraction)
tradeoff_test(mdp_json_test mdp_json_test.cpp tradeoff_abstraction)
tradeoff_test(robot_dynamics_test robot_dynamics_test.cpp tradeoff_abstraction)
tradeoff_test(covariance_lanes_test covariance_lanes_test.cpp tradeoff_abstraction)
tradeoff_test(law_simulator_test law_simulator_test.cpp tradeoff_abstraction)
tradeoff_test(partial_measurement_test partial_measurement_test.cpp tradeoff_abstraction)
tradeoff_test(nominal_chain_test nominal_chain_test.cpp tradeoff_abstraction)
tradeoff_test(kernel_isa_test kernel_isa_test.cpp tradeoff_abstraction)
tradeoff_test(bounded_window_test bounded_window_test.cpp tradeoff_abstraction)

# The kernel is compiled once per instruction set: if one of those builds emitted an out-of-line
# copy of an inline function (a weak symbol), the linker could keep that copy for the whole
# program, and a CPU without the instruction set would fault in code that is not the kernel.
# Sanitizer and fuzzing builds instrument at -O1 and are meant for the machine they are built on.
if(NOT TRADEOFF_SANITIZE AND NOT TRADEOFF_FUZZ)
foreach(isa IN LISTS TRADEOFF_KERNEL_ISAS)
  add_test(NAME kernel_objects_share_no_code_${isa}
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kernel_objects_share_no_code.sh $<TARGET_OBJECTS:tradeoff_kernel_${isa}>
    COMMAND_EXPAND_LISTS)
endforeach()
# The check's negative control: the rest of the abstraction library has such copies.
add_test(NAME kernel_objects_share_no_code_detects_shared_code
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/kernel_objects_share_no_code.sh $<TARGET_FILE:tradeoff_abstraction>)
set_tests_properties(kernel_objects_share_no_code_detects_shared_code PROPERTIES WILL_FAIL TRUE)
endif()
tradeoff_test(localization_modules_test localization_modules_test.cpp tradeoff_abstraction tradeoff_solver)
