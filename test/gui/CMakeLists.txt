# The PRISM GUI check users make: exported models opened in the real xprism under Xvfb
# (scripts/prism-gui-check.sh). Exit 77 is a skip: no GUI, no Xvfb, or no display server here.
add_test(NAME prism_gui_check
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/prism_gui_test.sh $<TARGET_FILE:tradeoff> ${PROJECT_SOURCE_DIR})
set_tests_properties(prism_gui_check PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
