# The PRISM driver: running external PRISM / PRISM-games processes, parsing their logs and files.
file(GLOB TRADEOFF_DRIVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tradeoff_library(tradeoff_driver
  SOURCES ${TRADEOFF_DRIVER_SOURCES}
  DEPS tradeoff_solver tradeoff_exporters tradeoff_abstraction tradeoff_common fmt::fmt
       Boost::program_options nlohmann_json::nlohmann_json)
