# The documentation pictures: `docs/figures/make_all.sh <builddir>` regenerates
# the committed PNGs; the test regenerates them (fewer seeds) into a
# temporary directory and checks each one is produced. It is skipped
# (exit 77) without numpy/matplotlib, and in sanitizer builds (the Python
# interpreter is not instrumented).
fig_py = find_program('/usr/bin/python3', 'python3', required : false)
if fig_py.found() and is_variable('mmg_cal_lib') and get_option('b_sanitize') == 'none'
  fig_deps = [mmg_lib.get_shared_lib(), mmg_cal_lib.get_shared_lib()]
  if is_variable('mmg_sim_exe') and is_variable('mmg_azimuth_exe')
    fig_deps += [mmg_sim_exe, mmg_azimuth_exe]
  endif
  test('documentation figures', fig_py,
    args : [files('test_figures.py'), meson.project_build_root()],
    env : ['PYTHONDONTWRITEBYTECODE=1', 'MPLBACKEND=Agg'],
    depends : fig_deps, suite : 'docs', timeout : 300)
endif
