file(GLOB TRADEOFF_ABSTRACTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tradeoff_library(tradeoff_abstraction
  SOURCES ${TRADEOFF_ABSTRACTION_SOURCES}
  DEPS tradeoff_common Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)
target_include_directories(tradeoff_abstraction PUBLIC ${RANDOM123_INCLUDE_DIR})
