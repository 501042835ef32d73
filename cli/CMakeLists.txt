# The executable: main.cpp plus one cmd_<name>.cpp per subcommand (they self-register).
file(GLOB TRADEOFF_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(tradeoff ${TRADEOFF_CLI_SOURCES})
target_link_libraries(tradeoff PRIVATE tradeoff_sweep tradeoff_validation tradeoff_driver tradeoff_exporters
  tradeoff_solver tradeoff_abstraction tradeoff_common Boost::program_options fmt::fmt)
# The executable sits at the top of the build tree: build/tradeoff.
set_target_properties(tradeoff PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
