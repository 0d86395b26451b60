# Finite-element assembly, solvers, faults, model updating: Eigen, no Qt, no VTK.
rotortwin_add_layer(rotortwin_sim PUBLIC_LIBS rotortwin_core rotortwin_model Eigen3::Eigen
  PRIVATE_LIBS nlohmann_json::nlohmann_json Spectra::Spectra)
