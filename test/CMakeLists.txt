# Tests mirror the code tree: test/<folder>/<unit>_test.cpp, registered with tradeoff_test().
find_package(GTest REQUIRED)
include(GoogleTest)

# tradeoff_test(NAME SOURCE DEPS...): one test executable per unit.
option(TRADEOFF_SKIP_MISSING_TESTS "Skip tests whose source file does not exist yet" OFF)
function(tradeoff_test name source)
  if(TRADEOFF_SKIP_MISSING_TESTS AND NOT EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${source})
    message(WARNING "skipping test ${name}: ${source} not found")
    return()
  endif()
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    TRADEOFF_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TRADEOFF_BINARY="$<TARGET_FILE:tradeoff>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

file(GLOB TRADEOFF_TEST_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${TRADEOFF_TEST_DIRS})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
