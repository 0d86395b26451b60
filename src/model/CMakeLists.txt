# Rotor description and file format: plain C++, no Qt, no VTK.
rotortwin_add_layer(rotortwin_model PUBLIC_LIBS rotortwin_core PRIVATE_LIBS nlohmann_json::nlohmann_json)
