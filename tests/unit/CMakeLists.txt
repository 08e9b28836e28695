deal_ii_pickup_tests()
set_tests_properties(unit/output_series.${SUTURE_BUILD_SUFFIX} PROPERTIES
  FIXTURES_SETUP unit_output_series)
