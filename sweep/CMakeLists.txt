# Design sweeps: the sweep file, the planned designs, their results and summaries, and the two
# ways of running them (local processes, a Slurm job array).
file(GLOB TRADEOFF_SWEEP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tradeoff_library(tradeoff_sweep
  SOURCES ${TRADEOFF_SWEEP_SOURCES}
  DEPS tradeoff_validation tradeoff_driver tradeoff_solver tradeoff_abstraction tradeoff_common
       yaml-cpp fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
