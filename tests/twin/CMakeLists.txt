# The twin layer: the conventions header (closed forms, unit definitions), the option tables,
# and each use case run through the CLI and through the workbench's code path on the same
# input, finding the same numbers (issue 10).
rotortwin_add_test(NAME test_twin_conventions SOURCES ConventionsTest.cpp
  LIBS rotortwin_twin LABELS unit)
if(TARGET rotortwin-cli AND TARGET rotortwin_workbench)
  rotortwin_add_test(NAME test_twin_front_ends SOURCES FrontEndsAgreeTest.cpp
    LIBS rotortwin_workbench rotortwin_twin nlohmann_json::nlohmann_json LABELS unit data)
  target_compile_definitions(test_twin_front_ends PRIVATE
    ROTORTWIN_CLI="$<TARGET_FILE:rotortwin-cli>")
  add_dependencies(test_twin_front_ends rotortwin-cli)
  # unbalance and simulate --speed-control --json are run documents: schema, round trip
  # against the twin use cases, closed forms (Jeffcott peak and phase, keyphasor period).
  rotortwin_add_test(NAME test_twin_cli_run_documents SOURCES CliRunDocumentsTest.cpp
    LIBS rotortwin_twin LABELS unit data)
  target_compile_definitions(test_twin_cli_run_documents PRIVATE
    ROTORTWIN_CLI="$<TARGET_FILE:rotortwin-cli>")
  add_dependencies(test_twin_cli_run_documents rotortwin-cli)
endif()
# Issue 11: the measurements a model names (the shipped fitted model's run-up and dwell tables).
rotortwin_add_test(NAME test_twin_attached_measurements SOURCES AttachedMeasurementsTest.cpp
  LIBS rotortwin_twin LABELS unit data)
# Issue 10 item 2: the run document, every result type written and read back, and refused
# documents naming the field.
rotortwin_add_test(NAME test_twin_run_document SOURCES RunDocumentTest.cpp
  LIBS rotortwin_twin LABELS unit data)
