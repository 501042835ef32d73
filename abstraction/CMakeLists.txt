file(GLOB TRADEOFF_ABSTRACTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
tradeoff_library(tradeoff_abstraction
  SOURCES ${TRADEOFF_ABSTRACTION_SOURCES}
  DEPS tradeoff_common Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)
target_include_directories(tradeoff_abstraction PUBLIC ${RANDOM123_INCLUDE_DIR})

# The particle kernel: fast-math lets GCC call glibc's vector cos/log (libmvec); AVX2/FMA when
# this machine has them. Results stay deterministic for one binary on one machine.
include(CheckCXXSourceRuns)
check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") && __builtin_cpu_supports(\"fma\") ? 0 : 1; }"
  TRADEOFF_HOST_HAS_AVX2)
set(TRADEOFF_KERNEL_FLAGS -ffast-math)
if(TRADEOFF_HOST_HAS_AVX2)
  # Eigen objects cross into this file from files built without AVX: keep Eigen's alignment
  # assumption at the SSE2 value every other file uses, or aligned loads fault.
  list(APPEND TRADEOFF_KERNEL_FLAGS -mavx2 -mfma -DEIGEN_MAX_ALIGN_BYTES=16 -DEIGEN_MAX_STATIC_ALIGN_BYTES=16)
endif()
set_source_files_properties(law_simulator.cpp covariance_lanes.cpp PROPERTIES COMPILE_OPTIONS "${TRADEOFF_KERNEL_FLAGS}")
