# Filled in by the exporters work; an empty interface library until then.
add_library(tradeoff_exporters INTERFACE)
target_link_libraries(tradeoff_exporters INTERFACE tradeoff_abstraction)
