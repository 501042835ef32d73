# Tests mirror the code tree: test/<folder>/<unit>_test.cpp, registered with tradeoff_test().
find_package(GTest REQUIRED)
include(GoogleTest)

# The tests of code that reads untrusted input (scenarios, mdp.json, explicit files, PRISM's logs
# and exports, the command line) or meets a hostile environment: labelled `inputs`, and built by
# the target `input_tests` with the `tradeoff` binary they drive. CI runs them under the sanitizers
# (scripts/asan.sh --inputs); the whole suite under the sanitizers takes too long for every run.
set(TRADEOFF_INPUT_TESTS
  scenario_loader_test mdp_json_test triangular_mdp_test explicit_reader_test cli_abstract_test
  prism_log_test prism_results_test prism_strategy_test prism_pareto_files_test
  prism_explicit_files_test prism_installation_test process_runner_test
  atomic_file_test staged_directory_test solver_brute_force_test solver_cli_test
  bad_inputs_test hostile_inputs_test atomic_outputs_test environment_errors_test memory_cap_test
  sweep_spec_test cli_output_paths_test integer_fields_test)

# tradeoff_test(NAME SOURCE DEPS...): one test executable per unit.
option(TRADEOFF_SKIP_MISSING_TESTS "Skip tests whose source file does not exist yet" OFF)
function(tradeoff_test name source)
  if(TRADEOFF_SKIP_MISSING_TESTS AND NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${source})
    message(WARNING "skipping test ${name}: ${source} not found")
    return()
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    TRADEOFF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TRADEOFF_BINARY="$<TARGET_FILE:tradeoff>")
  set(labels "")
  if(name IN_LIST TRADEOFF_INPUT_TESTS)
    set(labels inputs)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS "${labels}")
endfunction()

file(GLOB TRADEOFF_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${TRADEOFF_TEST_DIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

add_custom_target(input_tests DEPENDS tradeoff ${TRADEOFF_INPUT_TESTS})
