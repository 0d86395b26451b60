# The use cases both front ends call, each with one options struct and one typed result.
# Plain C++ above model, io, signal and sim: no Qt, no VTK.
rotortwin_add_layer(rotortwin_twin
  PUBLIC_LIBS rotortwin_model rotortwin_io rotortwin_signal rotortwin_sim)
add_library(rotortwin::twin ALIAS rotortwin_twin)
