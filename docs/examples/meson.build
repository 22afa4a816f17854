# The API reference's examples (include/mmg/*.h name them in "Example:"
# lines): one small program per main function, built and run by the tests
# (suite 'docs'). Samples come from libmmg-cal's simulator, so each runs in
# well under a second and checks its own result (exit status 0).
doc_examples = {
  'create' : 'mmg_config_init, mmg_config_check, mmg_create, mmg_destroy',
  'create_in' : 'mmg_footprint, mmg_create_in (caller memory)',
  'feed' : 'mmg_feed_samples, mmg_feed_samples_f64, chunking, NaN samples',
  'get_azimuth' : 'mmg_get_azimuth: states and flags',
  'positions' : 'mmg_set_position: four positions, bias removed',
  'attitude' : 'mmg_set_attitude: tilted base, two positions',
  'calibration' : 'mmg_load_calibration, mmg_set_temperature',
  'read_output' : 'mmg_read_output, mmg_output_dropped',
  'cal_steady' : 'mmg_cal_steady: exact gains, Floquet stability',
  'cal_table' : 'mmg_cal_table_build, mmg_cal_table_check, mmg_cal_table_point',
  'cal_fit' : 'mmg_cal_fit: five parameters from rate-table runs',
  'sim' : 'mmg_sim_create, mmg_sim_generate, orientation, update, truth',
}
foreach name, what : doc_examples
  test('example ' + name,
    executable('example-' + name.underscorify(), name + '.c',
      dependencies : [mmg_cal_dep, libm], install : false),
    suite : 'docs', timeout : 120)
endforeach
