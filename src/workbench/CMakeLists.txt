# The workbench: main window, panels, project, undo, live tuning, report. It drives the model,
# signal, sim and io libraries and shows their results through src/views; it computes nothing
# they compute. Designer forms live in ui/, icons in resources/, translations in translations/.
# Multimedia: the Live panel's sound-card input (Debian qt6-multimedia-dev).
find_package(Qt6 6.4 REQUIRED COMPONENTS Concurrent Multimedia)

file(GLOB_RECURSE workbench_sources CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
file(GLOB workbench_forms CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/ui/*.ui)
add_library(rotortwin_workbench STATIC ${workbench_sources} ${workbench_forms}
  ${PROJECT_SOURCE_DIR}/resources/rotortwin.qrc)
target_include_directories(rotortwin_workbench PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rotortwin_workbench
  PUBLIC rotortwin_views rotortwin_model rotortwin_sim rotortwin_signal rotortwin_io rotortwin_twin
    Qt6::Widgets Qt6::Charts Qt6::PrintSupport Qt6::Svg Qt6::Concurrent Qt6::Multimedia
  PRIVATE nlohmann_json::nlohmann_json)
set_target_properties(rotortwin_workbench PROPERTIES
  AUTOMOC ON AUTOUIC ON AUTORCC ON
  AUTOUIC_SEARCH_PATHS ${PROJECT_SOURCE_DIR}/ui
  POSITION_INDEPENDENT_CODE ON)
target_compile_definitions(rotortwin_workbench PUBLIC QT_NO_KEYWORDS
  PRIVATE ROTORTWIN_MODELS_DIR_DEFAULT="${PROJECT_SOURCE_DIR}/models")
rotortwin_target_defaults(rotortwin_workbench)
# Where the installed executable finds share/rotortwin (models, translations), relative to its
# own folder; set on the one file that uses it so the rest of the library keeps its flags.
file(RELATIVE_PATH rotortwin_bin_to_data /prefix/${CMAKE_INSTALL_BINDIR}
  /prefix/${CMAKE_INSTALL_DATADIR}/rotortwin)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/InstallLocations.cpp PROPERTIES
  COMPILE_DEFINITIONS ROTORTWIN_BIN_TO_DATA="${rotortwin_bin_to_data}")

# English (source strings, plural forms) and Norwegian bokmal; lrelease runs at build time and
# the .qm files are embedded under :/i18n. Update the .ts files with the
# rotortwin_workbench_lupdate target. lupdate scans the workbench sources and forms and also
# src/views (its tr() strings are shown through the same translator); SOURCES only tells lupdate
# what to read and adds nothing to the library.
file(GLOB_RECURSE workbench_view_sources CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/src/views/*.cpp ${PROJECT_SOURCE_DIR}/src/views/*.h)
qt_add_translations(rotortwin_workbench
  TS_FILES ${PROJECT_SOURCE_DIR}/translations/rotortwin_en.ts
    ${PROJECT_SOURCE_DIR}/translations/rotortwin_nb.ts
  SOURCES ${workbench_sources} ${workbench_forms} ${workbench_view_sources}
  RESOURCE_PREFIX /i18n)
# The same .qm files installed (AppSettings loads them before the embedded copies).
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/rotortwin_en.qm ${CMAKE_CURRENT_BINARY_DIR}/rotortwin_nb.qm
  DESTINATION ${CMAKE_INSTALL_DATADIR}/rotortwin/translations)
