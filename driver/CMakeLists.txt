# Filled in by the driver work; an empty interface library until then.
add_library(tradeoff_driver INTERFACE)
target_link_libraries(tradeoff_driver INTERFACE tradeoff_abstraction)
