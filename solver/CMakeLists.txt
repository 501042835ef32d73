# Filled in by the solver work; an empty interface library until then.
add_library(tradeoff_solver INTERFACE)
target_link_libraries(tradeoff_solver INTERFACE tradeoff_abstraction)
