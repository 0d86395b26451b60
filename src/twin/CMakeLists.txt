# The use cases both front ends call (measure nx vectors, diagnose against the twin, identify
# modes, ...), each with one options struct (its table in OptionTable.h) and one typed result.
# Plain C++ above model, io, signal and sim: no Qt, no VTK.
rotortwin_add_layer(rotortwin_twin
  PUBLIC_LIBS rotortwin_core rotortwin_model rotortwin_io rotortwin_signal rotortwin_sim
    nlohmann_json::nlohmann_json)
add_library(rotortwin::twin ALIAS rotortwin_twin)
