# Rig-log readers and writers: libmatio, libsndfile, zlib (MAT layout check), nlohmann-json
# (channel maps, JSON sample blocks), libmosquitto (MQTT live streams); no Qt, no VTK.
rotortwin_add_layer(rotortwin_io PUBLIC_LIBS rotortwin_core
  PRIVATE_LIBS rotortwin_model PkgConfig::MATIO PkgConfig::SNDFILE ZLIB::ZLIB
    nlohmann_json::nlohmann_json PkgConfig::MOSQUITTO
  Threads::Threads)
