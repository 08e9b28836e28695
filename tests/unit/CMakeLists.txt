deal_ii_pickup_tests()
set_property(TEST unit/output_series.${SUTURE_BUILD_SUFFIX} APPEND PROPERTY FIXTURES_SETUP unit_output_series)

suture_private_mpi_folders()
