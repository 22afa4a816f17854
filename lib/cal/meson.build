# libmmg-cal: offline module (exact solver, Floquet, tables, simulator).
cal_sources = files(
  'steady.c',
  'table_build.c',
  'fit_demod.c',
  'fit.c',
)

cal_map = files('libmmg-cal.map')
cal_vflag = '-Wl,--version-script,@0@'.format(meson.current_source_dir() / 'libmmg-cal.map')
cal_link_args = []
if cc.has_multi_link_arguments(cal_vflag)
  cal_link_args += cal_vflag
endif

# The model code is shared with the runtime through the (hidden) internal
# archive; libmmg-cal exports only mmg_cal_* and mmg_sim_*.
mmg_cal_internal = static_library('mmg_cal_internal', cal_sources + sim_sources,
  include_directories : [inc, libinc],
  c_args : mmg_c_args + ['-DMMG_STATIC'],
  dependencies : libm,
  pic : true,
  gnu_symbol_visibility : 'hidden')

mmg_cal_lib = both_libraries('mmg-cal',
  link_whole : [mmg_cal_internal],
  link_with : [mmg_internal],
  dependencies : libm,
  link_args : cal_link_args,
  link_depends : cal_map,
  version : mmg_libversion,
  soversion : mmg_soversion,
  install : true)

mmg_cal_dep = declare_dependency(include_directories : inc,
  link_with : [mmg_cal_lib.get_shared_lib(), mmg_lib.get_shared_lib()], dependencies : libm)
mmg_cal_static_dep = declare_dependency(include_directories : inc,
  compile_args : '-DMMG_STATIC',
  link_with : [mmg_cal_lib.get_static_lib(), mmg_lib.get_static_lib()], dependencies : libm)
# white-box: cal internals + runtime internals
mmg_cal_internal_dep = declare_dependency(include_directories : [inc, libinc],
  compile_args : '-DMMG_STATIC', link_with : [mmg_cal_internal, mmg_internal], dependencies : libm)
meson.override_dependency('mmg-cal', mmg_cal_dep)

install_headers('../../include/mmg/cal.h', '../../include/mmg/sim.h', subdir : 'mmg')
pkg.generate(mmg_cal_lib.get_shared_lib(), name : 'mmg-cal',
  filebase : 'mmg-cal',
  description : 'libmmg offline module: exact eq. (7) solver, simulator, calibration tables',
  requires : 'mmg',
  libraries_private : libm,
  version : meson.project_version())
