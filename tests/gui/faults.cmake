# The Faults panel (load cases, updating, fault identification, diagnosis) driven with QTest on
# the shipped RK 4 model and its simulated sample log. Needs a display (xvfb-run) for the charts.
rotortwin_add_test(NAME FaultsPanelTest SOURCES FaultsPanelTest.cpp
  LIBS rotortwin_workbench LABELS gui TIMEOUT 900)
# The Balancing panel driven with QTest on the fitted RK 4 twin (simulated runs written as vector
# tables in the test's temporary folder).
rotortwin_add_test(NAME BalancingPanelGuiTest SOURCES BalancingPanelGuiTest.cpp
  LIBS rotortwin_workbench LABELS gui TIMEOUT 300)
