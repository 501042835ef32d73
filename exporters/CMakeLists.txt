# Exporters: the MDP as PRISM / PRISM-games models and properties, PRISM explicit files (and
# their reader), and DOT drawings. Formats are described in docs/exporters.md.
file(GLOB TRADEOFF_EXPORTERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tradeoff_library(tradeoff_exporters
  SOURCES ${TRADEOFF_EXPORTERS_SOURCES}
  DEPS tradeoff_abstraction tradeoff_common)
