rotortwin_add_test(NAME test_layering SOURCES LayeringTest.cpp LIBS Qt6::Core LABELS unit)
rotortwin_add_test(NAME test_unique_class_names SOURCES UniqueClassNamesTest.cpp LIBS Qt6::Core LABELS unit)
