# Benchmarks of the simulator (not installed, not run by `meson test`).
#   build-dir/bench/sim_speed [runs]    60 s of the default profile
#   build-dir/bench/sim_vs_gsl [runs]   against GSL rk8pd (only if GSL is found)
# GSL is a dependency of this benchmark only, never of the libraries.
# sim_vs_gsl is a front end of mmg-bench's comparison (tools/bench/sim_gsl.c).
executable('sim_speed', 'sim_speed.c', dependencies : [mmg_cal_dep], install : false)

gsl_dep = dependency('gsl', required : false)
if gsl_dep.found()
  executable('sim_vs_gsl', 'sim_vs_gsl.c', '../tools/bench/sim_gsl.c', '../tools/bench/util.c',
    include_directories : include_directories('../tools/bench'), c_args : ['-DMMG_BENCH_HAVE_GSL'],
    dependencies : [gsl_dep, mmg_cal_internal_dep], install : false)
endif
