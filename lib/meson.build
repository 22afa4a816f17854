# libmmg: the runtime. Its internals are one static (PIC) library so that
# libmmg-cal and the white-box tests can link them; only mmg_* public
# functions are exported from the shared object (visibility + version map).
mmg_c_args = ['-DMMG_BUILDING']

runtime_sources = files(
  'common/msg.c',
  'dsp/nco.c',
  'dsp/frontend.c',
  'dsp/biquad.c',
  'dsp/chain.c',
  'model/hill.c',
  'model/averaged.c',
  'model/floquet.c',
  'model/geometry.c',
  'model/plant.c',
  'estim/herm.c',
  'estim/chol.c',
  'estim/lsq.c',
  'estim/segment.c',
  'estim/positions.c',
  'table/table.c',
  'core/config.c',
  'core/error.c',
  'core/handle.c',
  'core/heap.c',
  'core/stream.c',
  'core/azimuth.c',
  'core/calibration.c',
)

mapfile = files('libmmg.map')
vflag = '-Wl,--version-script,@0@'.format(meson.current_source_dir() / 'libmmg.map')
mmg_link_args = []
if cc.has_multi_link_arguments(vflag)
  mmg_link_args += vflag
endif
mmg_link_args += cc.get_supported_link_arguments(['-Wl,--gc-sections'])
if host_machine.system() == 'none'
  # bare metal (cross/cortex-m*.ini): the toolchain's specs add crt0, which
  # needs main(), to every link; the .so is meaningless there but keeps
  # both_libraries' targets, and firmware links libmmg.a
  mmg_link_args += '-nostartfiles'
endif

# one section per function, so the shared library's link can drop what no
# exported function reaches (e.g. the averaged closed form, used only by
# the tests and libmmg-cal)
section_args = cc.get_supported_arguments(['-ffunction-sections', '-fdata-sections'])
mmg_internal = static_library('mmg_internal', runtime_sources,
  include_directories : [inc, libinc],
  c_args : mmg_c_args + ['-DMMG_STATIC'] + section_args,
  dependencies : libm,
  pic : true,
  gnu_symbol_visibility : 'hidden')

mmg_lib = both_libraries('mmg',
  link_whole : mmg_internal,
  include_directories : inc, # also puts -I<src>/include into the uninstalled mmg.pc
  dependencies : libm,
  link_args : mmg_link_args,
  link_depends : mapfile,
  version : mmg_libversion,
  soversion : mmg_soversion,
  install : true)

mmg_dep = declare_dependency(include_directories : inc,
  link_with : mmg_lib.get_shared_lib(), dependencies : libm)
mmg_static_dep = declare_dependency(include_directories : inc,
  compile_args : '-DMMG_STATIC', link_with : mmg_lib.get_static_lib(), dependencies : libm)
# white-box tests: internals plus the private include path
mmg_internal_dep = declare_dependency(include_directories : [inc, libinc],
  compile_args : '-DMMG_STATIC', link_with : mmg_internal, dependencies : libm)
meson.override_dependency('mmg', mmg_dep)

install_headers('../include/mmg/mmg.h', subdir : 'mmg')
pkg = import('pkgconfig')
pkg.generate(mmg_lib.get_shared_lib(), name : 'mmg',
  filebase : 'mmg',
  description : 'Parametrically excited MEMS gyrocompass runtime (true-north azimuth)',
  libraries_private : libm,
  version : meson.project_version())

if not (meson.is_cross_build() or get_option('runtime_only'))
  subdir('sim')  # sim_sources
  subdir('cal')  # libmmg-cal from cal_sources + sim_sources
endif
