# The tracking twin (src/sim/estimation): unbalance Kalman filter, change detection, residuals.
rotortwin_add_test(NAME test_estimation_tracking SOURCES TrackingFilterTest.cpp SimulatedRun.h
  LIBS rotortwin_sim LABELS unit)
