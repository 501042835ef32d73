# Benchmarks: added by each part of the work.
find_package(benchmark REQUIRED)
add_executable(validation_bench validation_bench.cpp)
target_link_libraries(validation_bench PRIVATE tradeoff_validation benchmark::benchmark)
target_compile_definitions(validation_bench PRIVATE TRADEOFF_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_executable(solver_bench solver_bench.cpp)
target_link_libraries(solver_bench PRIVATE tradeoff_solver benchmark::benchmark)
