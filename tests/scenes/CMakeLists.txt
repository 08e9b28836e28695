deal_ii_pickup_tests()
set_tests_properties(scenes/v_wound_reference.${SUTURE_BUILD_SUFFIX} PROPERTIES
  FIXTURES_SETUP scene_v_wound_reference)
