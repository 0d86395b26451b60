rotortwin_add_test(NAME test_layering SOURCES LayeringTest.cpp LIBS Qt6::Core LABELS unit)
rotortwin_add_test(NAME test_unique_class_names SOURCES UniqueClassNamesTest.cpp LIBS Qt6::Core LABELS unit)
# Every text of the workbench and the views has its Norwegian translation (lupdate from the Qt 6
# tools the build uses extracts them into a copy of translations/rotortwin_nb.ts).
if(ROTORTWIN_BUILD_GUI)
  find_package(Qt6 REQUIRED COMPONENTS LinguistTools Charts)
  rotortwin_add_test(NAME test_translations_complete SOURCES TranslationsCompleteTest.cpp
    LIBS Qt6::Core LABELS unit TIMEOUT 300)
  target_compile_definitions(test_translations_complete PRIVATE
    ROTORTWIN_LUPDATE="$<TARGET_FILE:Qt6::lupdate>"
    ROTORTWIN_QT_INCLUDES="$<JOIN:$<TARGET_PROPERTY:Qt6::Charts,INTERFACE_INCLUDE_DIRECTORIES>,|>")
endif()
