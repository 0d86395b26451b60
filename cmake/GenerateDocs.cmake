# Build-time generation of the installed documentation (cmake -P), run after rotortwin-cli is
# built: the man pages and the bash completion come from the CLI's own help (its --man,
# --list-commands and --bash-completion), so they list exactly the commands the program has.
# Variables: CLI (the built rotortwin-cli), SOURCE_DIR, OUT_DIR, VERSION, CONTACT.
cmake_minimum_required(VERSION 3.25)

function(run_cli output)
  execute_process(COMMAND ${CLI} ${ARGN} OUTPUT_FILE ${output} RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "rotortwin-cli ${ARGN} failed (${result})")
  endif()
endfunction()

# gzip -9n: maximum compression without a name or time stamp (Debian policy 12.3).
function(gzip_file file)
  execute_process(COMMAND gzip -9nf ${file} RESULT_VARIABLE result)
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "gzip ${file} failed")
  endif()
endfunction()

file(REMOVE_RECURSE ${OUT_DIR}/man ${OUT_DIR}/completion ${OUT_DIR}/doc)
file(MAKE_DIRECTORY ${OUT_DIR}/man ${OUT_DIR}/completion ${OUT_DIR}/doc)

run_cli(${OUT_DIR}/man/rotortwin-cli.1 --man)
execute_process(COMMAND ${CLI} --list-commands OUTPUT_VARIABLE names RESULT_VARIABLE result)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "rotortwin-cli --list-commands failed")
endif()
string(REGEX MATCHALL "[^\n]+" names "${names}")
foreach(name IN LISTS names)
  run_cli(${OUT_DIR}/man/rotortwin-cli-${name}.1 --man ${name})
endforeach()

set(PROJECT_VERSION ${VERSION})
set(ROTORTWIN_PACKAGE_CONTACT ${CONTACT})
configure_file(${SOURCE_DIR}/packaging/rotortwin.1.in ${OUT_DIR}/man/rotortwin.1 @ONLY)
configure_file(${SOURCE_DIR}/packaging/rotortwin-bench.1.in ${OUT_DIR}/man/rotortwin-bench.1 @ONLY)
file(GLOB pages ${OUT_DIR}/man/*.1)
foreach(page IN LISTS pages)
  gzip_file(${page})
endforeach()

configure_file(${SOURCE_DIR}/packaging/changelog.in ${OUT_DIR}/doc/changelog @ONLY)
gzip_file(${OUT_DIR}/doc/changelog)

run_cli(${OUT_DIR}/completion/rotortwin-cli --bash-completion)
file(TOUCH ${OUT_DIR}/stamp)
