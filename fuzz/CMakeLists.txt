# libFuzzer targets (configure with CXX=clang++ and -DTRADEOFF_FUZZ=ON; the whole tree is then
# built with -fsanitize=fuzzer-no-link,address,undefined). Run them with `make fuzz FUZZ_SECONDS=N`.
foreach(target scenario_loader mdp_json explicit_reader prism_log prism_strategy)
  add_executable(fuzz_${target} ${target}_fuzz.cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  list(APPEND TRADEOFF_FUZZ_TARGETS fuzz_${target})
endforeach()
target_link_libraries(fuzz_scenario_loader PRIVATE tradeoff_abstraction)
target_link_libraries(fuzz_mdp_json PRIVATE tradeoff_abstraction)
target_link_libraries(fuzz_explicit_reader PRIVATE tradeoff_exporters)
target_link_libraries(fuzz_prism_log PRIVATE tradeoff_driver)
target_link_libraries(fuzz_prism_strategy PRIVATE tradeoff_driver)
add_custom_target(fuzz_all DEPENDS ${TRADEOFF_FUZZ_TARGETS})
