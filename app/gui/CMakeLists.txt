# The `rotortwin` desktop application: a thin main over the workbench library.
add_executable(rotortwin main.cpp TestControl.cpp TestControl.h)
target_link_libraries(rotortwin PRIVATE rotortwin_workbench)
rotortwin_target_defaults(rotortwin)
