# Closed-loop Monte-Carlo validation of schedules, its files (validation.json, tables,
# trajectories) and the gnuplot figures of `tradeoff run`.
file(GLOB TRADEOFF_VALIDATION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tradeoff_library(tradeoff_validation
  SOURCES ${TRADEOFF_VALIDATION_SOURCES}
  DEPS tradeoff_solver tradeoff_abstraction tradeoff_common fmt::fmt
       nlohmann_json::nlohmann_json Threads::Threads)
# Where `tradeoff` finds the gnuplot scripts when TRADEOFF_SCRIPTS_DIR is not set.
target_compile_definitions(tradeoff_validation PRIVATE
  TRADEOFF_DEFAULT_SCRIPTS_DIR="${PROJECT_SOURCE_DIR}/scripts")
