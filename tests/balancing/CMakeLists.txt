# Balancing (src/sim/balancing): influence coefficients, model-based and hybrid estimation, hole
# splitting, ISO 21940-11 grades; the identification on the RK 4 campaign; rotortwin-cli balance.
rotortwin_add_test(NAME test_balancing SOURCES BalancingTest.cpp
  LIBS rotortwin_sim LABELS unit)
if(TARGET rotortwin-cli)
  rotortwin_add_test(NAME test_balancing_campaign SOURCES BalancingCampaignTest.cpp
    LIBS rotortwin_sim nlohmann_json::nlohmann_json LABELS unit data)
  target_compile_definitions(test_balancing_campaign PRIVATE
    ROTORTWIN_CLI="$<TARGET_FILE:rotortwin-cli>")
  add_dependencies(test_balancing_campaign rotortwin-cli)
endif()
