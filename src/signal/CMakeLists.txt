# Spectra, filtering, order tracking, modal identification: Eigen and FFTW, no Qt, no VTK.
rotortwin_add_layer(rotortwin_signal PUBLIC_LIBS rotortwin_core Eigen3::Eigen PRIVATE_LIBS PkgConfig::FFTW3 Threads::Threads)
