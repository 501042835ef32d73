# tradeoff_solver: the exact embedded multi-objective solver (weighted sums, Qhull refinement of
# the Pareto front, GLPK queries over occupation measures, schedules and their files).
file(GLOB TRADEOFF_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tradeoff_library(tradeoff_solver
  SOURCES ${TRADEOFF_SOLVER_SOURCES}
  DEPS tradeoff_abstraction tradeoff_common Qhull::qhull_r ${GLPK_LIBRARY}
       Eigen3::Eigen nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
target_include_directories(tradeoff_solver PUBLIC ${GLPK_INCLUDE_DIR})
