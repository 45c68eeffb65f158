# The shared tool scripts: charts (tools/plot), progress from a script (marblebot-progress),
# the architecture pictures against DESIGN.md's channel table (tools/draw-architecture).
add_test(NAME tools.plot_draws_a_png_and_refuses_bad_commands
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts_test.sh plot ${CMAKE_SOURCE_DIR}/tools/plot)
add_test(NAME tools.progress_cli_prints_one_line_per_call
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/scripts_test.sh progress $<TARGET_FILE:marblebot-progress>)
set_tests_properties(tools.plot_draws_a_png_and_refuses_bad_commands
  tools.progress_cli_prints_one_line_per_call PROPERTIES TIMEOUT 30 LABELS tools)
if(EXISTS ${MARBLEBOT_SHARED_DIR}/DESIGN.md)
  add_test(NAME tools.architecture_pictures_match_the_channel_table
    COMMAND python3 ${CMAKE_SOURCE_DIR}/tools/draw-architecture --check
            --design ${MARBLEBOT_SHARED_DIR}/DESIGN.md)
  set_tests_properties(tools.architecture_pictures_match_the_channel_table
    PROPERTIES TIMEOUT 30 LABELS tools)
endif()
