# Conventions every layer shares (pi, speeds, phase lag, measured-minus-model differences, the
# one unit table): header-only, the C++ standard library only, below every other layer.
add_library(rotortwin_core INTERFACE)
add_library(rotortwin::core ALIAS rotortwin_core)
target_include_directories(rotortwin_core INTERFACE ${PROJECT_SOURCE_DIR}/src)
target_compile_features(rotortwin_core INTERFACE cxx_std_20)
