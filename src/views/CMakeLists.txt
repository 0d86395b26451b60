# Qt Charts plots and the VTK 3D shaft view. Views show data that the other layers computed;
# they take plain structs (ViewData.h) and compute no FFT, FE or identification themselves.
#
# The VTK code (vtk/) is a module of its own, loaded when the first 3D view is made
# (ShaftRenderBackend.h): the programs do not link VTK, so its 30-odd libraries are neither
# loaded nor relocated before the window's first paint.
rotortwin_add_layer(rotortwin_views
  PUBLIC_LIBS rotortwin_model Qt6::Widgets Qt6::Charts Qt6::Svg
  EXCLUDE_DIRS vtk)
set_target_properties(rotortwin_views PROPERTIES AUTOMOC ON)
target_compile_definitions(rotortwin_views PUBLIC QT_NO_KEYWORDS)

add_library(rotortwin_views_vtk MODULE vtk/ShaftActors.cpp vtk/ShaftActors.h
  vtk/VtkShaftFrameBackend.cpp)
target_include_directories(rotortwin_views_vtk PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotortwin_views_vtk PRIVATE Qt6::Gui
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources VTK::FiltersCore VTK::FiltersGeneral
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType)
target_compile_definitions(rotortwin_views_vtk PRIVATE QT_NO_KEYWORDS)
set_target_properties(rotortwin_views_vtk PROPERTIES AUTOMOC ON PREFIX "lib"
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
rotortwin_target_defaults(rotortwin_views_vtk)
vtk_module_autoinit(TARGETS rotortwin_views_vtk MODULES VTK::CommonCore VTK::CommonDataModel
  VTK::FiltersSources VTK::FiltersCore VTK::FiltersGeneral VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::RenderingFreeType)
install(TARGETS rotortwin_views_vtk LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/rotortwin)

# Where the views find the module: installed (relative to the program's folder), else here.
file(RELATIVE_PATH rotortwin_vtk_module_from_bindir ${CMAKE_INSTALL_FULL_BINDIR}
  ${CMAKE_INSTALL_FULL_LIBDIR}/rotortwin/librotortwin_views_vtk.so)
target_compile_definitions(rotortwin_views PRIVATE
  ROTORTWIN_VTK_MODULE_FROM_BINDIR="${rotortwin_vtk_module_from_bindir}"
  ROTORTWIN_VTK_MODULE_BUILD_PATH="$<TARGET_FILE:rotortwin_views_vtk>")
add_dependencies(rotortwin_views rotortwin_views_vtk)
