# The example Makefile pipeline (examples/pipeline/) run as a user runs it, with make -j2.
add_test(NAME example_pipeline
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/pipeline_test.sh $<TARGET_FILE:tradeoff> ${PROJECT_SOURCE_DIR})
set_tests_properties(example_pipeline PROPERTIES TIMEOUT 600)
