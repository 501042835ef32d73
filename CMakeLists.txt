# tradeoff: resource-performance trade-off analysis for mobile robots.
# One static library per code folder; the `tradeoff` executable links them all.
cmake_minimum_required(VERSION 3.20)
project(tradeoff VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TRADEOFF_WERROR "Treat warnings as errors" OFF)
option(TRADEOFF_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TRADEOFF_BENCH "Build the benchmarks in bench/" ON)
option(TRADEOFF_FUZZ "Build libFuzzer targets (needs clang)" OFF)

add_compile_options(-Wall -Wextra)
if(TRADEOFF_WERROR)
  add_compile_options(-Werror)
endif()
# GCC 12 at -O2/-O3 reports a false -Wrestrict inside libstdc++ for `"literal" + std::string`
# (GCC bug 105329); it is not a defect of this code.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()
if(TRADEOFF_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # With the sanitizers' instrumentation GCC 12 reports false -Wmaybe-uninitialized warnings inside
  # std::regex and std::function; the Release tree keeps the warning (and -Werror) for this code.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
  add_link_options(-fsanitize=address,undefined)
endif()
if(TRADEOFF_FUZZ)
  # Coverage instrumentation for every library; the fuzz/ executables add the libFuzzer main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt REQUIRED)
find_package(Threads REQUIRED)
find_package(Qhull REQUIRED)
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)

set(TRADEOFF_VERSION "${PROJECT_VERSION}")
include_directories(${PROJECT_SOURCE_DIR})

# tradeoff_library(NAME SOURCES... DEPS ...): one library per code folder.
function(tradeoff_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  target_link_libraries(${name} PUBLIC ${ARG_DEPS})
  target_compile_definitions(${name} PUBLIC TRADEOFF_VERSION="${TRADEOFF_VERSION}")
endfunction()

add_subdirectory(common)
add_subdirectory(abstraction)
add_subdirectory(solver)
add_subdirectory(exporters)
add_subdirectory(driver)
add_subdirectory(validation)
add_subdirectory(sweep)
add_subdirectory(cli)

enable_testing()
add_subdirectory(test)
if(TRADEOFF_BENCH)
  add_subdirectory(bench)
endif()
if(TRADEOFF_FUZZ)
  add_subdirectory(fuzz)
endif()
