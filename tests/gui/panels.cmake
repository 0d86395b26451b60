# The panels' behaviour as users met it (issue 9): critical-speed table, the view of a new run,
# 1280 x 800 minimum sizes, the Faults diagnosis (cleared on a new log or an error; bearing
# defects without a keyphasor, checked against rotortwin-cli), the modal panel's accept into a
# bearing, Norwegian window titles. Needs a display (xvfb-run).
rotortwin_add_test(NAME PanelBehaviourGuiTest SOURCES PanelBehaviourGuiTest.cpp
  LIBS rotortwin_workbench LABELS gui TIMEOUT 1800)
target_compile_definitions(PanelBehaviourGuiTest PRIVATE
  ROTORTWIN_CLI_PATH="$<TARGET_FILE:rotortwin-cli>")
add_dependencies(PanelBehaviourGuiTest rotortwin-cli)
