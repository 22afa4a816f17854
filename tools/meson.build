# Command-line tools (installed). The demo is the README's first command.
# Usage: docs/tools.md; recording format: docs/recording-format.md.
if sim_sources.length() > 0
  # Recording/sidecar reading and writing, the JSON parser, the shared
  # command-line helpers and the Allan deviation: one static library the
  # tools, the tests and the fuzz target (issue 6 (d), fuzz/) link.
  # mmg_rec_sources/mmg_rec_inc let a fuzzing build compile the parser
  # itself with coverage instrumentation.
  mmg_rec_sources = files('common/json.c', 'common/recording.c')
  mmg_rec_inc = include_directories('common')
  mmg_tools_common = static_library('mmg_tools_common',
    mmg_rec_sources + files('common/cli.c', 'common/allan.c', 'common/calmodel.c',
      'common/replay.c', 'common/fitplan.c'),
    include_directories : [inc, mmg_rec_inc],
    dependencies : [mmg_cal_dep])
  mmg_tools_dep = declare_dependency(link_with : mmg_tools_common,
    include_directories : mmg_rec_inc, dependencies : [mmg_cal_dep, libm])
  # the sidecar parser alone, for the fuzz target (static: no rpath needed)
  mmg_rec_dep = declare_dependency(
    link_with : static_library('mmg_rec', mmg_rec_sources,
      include_directories : [inc, mmg_rec_inc], c_args : ['-DMMG_STATIC']),
    include_directories : mmg_rec_inc)

  mmg_demo = executable('mmg-demo', 'src/mmg-demo.c',
    dependencies : [mmg_cal_dep], install : true)
  mmg_sim_exe = executable('mmg-sim', 'src/mmg-sim.c',
    dependencies : [mmg_tools_dep], install : true)
  mmg_azimuth_exe = executable('mmg-azimuth', 'src/mmg-azimuth.c',
    dependencies : [mmg_tools_dep], install : true)
  mmg_cal_exe = executable('mmg-cal', 'src/mmg-cal.c', 'src/mmg-cal-fit.c',
    dependencies : [mmg_tools_dep], install : true)
  mmg_allan_exe = executable('mmg-allan', 'src/mmg-allan.c',
    dependencies : [mmg_tools_dep], install : true)

  test('mmg-demo --help', mmg_demo, args : ['--help'], suite : 'tools')
  test('mmg-demo (5 s)', mmg_demo, args : ['--seconds', '5'], suite : 'tools')
  subdir('tests')

  # `ninja -C build figure4` regenerates docs/figures/figure4.png (Figure 4
  # of the paper) from the freshly built tools
  fig4_py = find_program('/usr/bin/python3', 'python3', required : false)
  if fig4_py.found()
    run_target('figure4',
      command : [fig4_py, meson.project_source_root() / 'docs/figures/figure4.py',
                 '--tools', meson.current_build_dir(),
                 '--out', meson.project_source_root() / 'docs/figures/figure4.png'],
      depends : [mmg_sim_exe, mmg_azimuth_exe, mmg_cal_exe])
  endif
endif

# mmg-bench (issue 7; docs/performance.md): throughput of the signal chain
# against a naive double chain and liquid-dsp, create/steady times,
# footprint, .text, subnormal input, accuracy, the simulator against GSL.
# White-box (links the runtime's internals, the same code as libmmg.so).
# liquid-dsp and GSL are optional, for this tool only.
if sim_sources.length() > 0
  mmg_bench_args = ['-DMMG_BENCH_LIBMMG="' + mmg_lib.get_shared_lib().full_path() + '"']
  mmg_bench_deps = [mmg_cal_internal_dep]
  mmg_bench_liquid = cc.find_library('liquid', has_headers : ['liquid/liquid.h'], required : false)
  if mmg_bench_liquid.found()
    mmg_bench_args += '-DMMG_BENCH_HAVE_LIQUID'
    mmg_bench_deps += mmg_bench_liquid
  endif
  mmg_bench_gsl = dependency('gsl', required : false)
  if mmg_bench_gsl.found()
    mmg_bench_args += '-DMMG_BENCH_HAVE_GSL'
    mmg_bench_deps += mmg_bench_gsl
  endif
  mmg_bench = executable('mmg-bench', 'src/mmg-bench.c', 'bench/util.c', 'bench/naive.c',
    'bench/liquid_chain.c', 'bench/sim_gsl.c', 'bench/accuracy.c',
    include_directories : include_directories('bench'), c_args : mmg_bench_args,
    dependencies : mmg_bench_deps, install : true)
  test('mmg-bench --help', mmg_bench, args : ['--help'], suite : 'tools')
  test('mmg-bench --quick', mmg_bench, args : ['--quick'], suite : 'tools', timeout : 600,
    is_parallel : false)
endif
