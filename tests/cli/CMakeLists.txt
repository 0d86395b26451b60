# rotortwin-cli's own command line: every command's --help, the man pages and the bash
# completion come from the parser that reads the arguments.
if(TARGET rotortwin-cli)
  rotortwin_add_test(NAME test_cli_help SOURCES CliHelpTest.cpp LIBS Qt6::Core rotortwin_twin
    LABELS unit)
  target_compile_definitions(test_cli_help PRIVATE
    ROTORTWIN_CLI_PATH="$<TARGET_FILE:rotortwin-cli>")
  add_dependencies(test_cli_help rotortwin-cli)
  # Issue 13 item 4: rotortwin-cli killed (SIGKILL) while it exports a time response and
  # while it writes a sweep shard; the output is the old file or the complete new one.
  rotortwin_add_test(NAME test_cli_kill SOURCES CliKillTest.cpp LIBS Qt6::Core LABELS unit
    TIMEOUT 900)
  target_compile_definitions(test_cli_kill PRIVATE
    ROTORTWIN_CLI_PATH="$<TARGET_FILE:rotortwin-cli>")
  add_dependencies(test_cli_kill rotortwin-cli)
endif()
