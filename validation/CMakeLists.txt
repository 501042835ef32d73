# Filled in by the validation work; an empty interface library until then.
add_library(tradeoff_validation INTERFACE)
target_link_libraries(tradeoff_validation INTERFACE tradeoff_abstraction)
