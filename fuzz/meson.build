# Fuzz targets (libFuzzer) and the robustness tests (tests/robust/, issue 6).
#
# -Dfuzzing=true (clang only): the targets are libFuzzer binaries over a
# coverage-instrumented copy of the libraries; tools/ci/60-fuzz.sh runs each
# for 60 s under ASan + UBSan. In every other build the same harnesses are
# linked with standalone_main.c and replay the committed corpus
# (fuzz/corpus/<target>/) as ordinary tests, suite 'fuzz'.
fuzz_targets = ['config', 'stream', 'table']
fuzz_inc = include_directories('.')
# (d) the recording sidecar parser of the tools (tools/meson.build defines
# its sources when the tools are built)
have_rec = is_variable('mmg_rec_sources')
if have_rec
  fuzz_targets += 'sidecar'
endif

if get_option('fuzzing')
  if cc.get_id() != 'clang'
    error('-Dfuzzing=true requires clang (CC=clang meson setup ...)')
  endif
  if not cc.has_argument('-fsanitize=fuzzer-no-link')
    error('clang lacks libFuzzer (install libclang-rt-14-dev)')
  endif
  # A UBSan finding must stop the fuzzer like an ASan one, whatever
  # UBSAN_OPTIONS says (by default UBSan reports and continues).
  fuzz_hard = get_option('b_sanitize') != 'none' ? ['-fno-sanitize-recover=all'] : []
  fuzz_lib = static_library('mmg_fuzz', runtime_sources + cal_sources + sim_sources,
    include_directories : [inc, libinc],
    c_args : mmg_c_args + ['-DMMG_STATIC', '-fsanitize=fuzzer-no-link'] + fuzz_hard,
    dependencies : libm)
  if have_rec
    fuzz_rec_lib = static_library('mmg_fuzz_rec', mmg_rec_sources,
      include_directories : [inc, mmg_rec_inc],
      c_args : ['-DMMG_STATIC', '-fsanitize=fuzzer-no-link'] + fuzz_hard)
  endif
endif

foreach t : fuzz_targets
  seeds = meson.current_source_dir() / 'corpus' / t
  if get_option('fuzzing')
    exe = executable('fuzz_' + t, 'fuzz_@0@.c'.format(t),
      include_directories : [inc, fuzz_inc] + (t == 'sidecar' ? [mmg_rec_inc] : []),
      c_args : ['-fsanitize=fuzzer', '-DMMG_STATIC'] + fuzz_hard,
      link_args : ['-fsanitize=fuzzer'],
      link_with : (t == 'sidecar' ? [fuzz_rec_lib] : []) + [fuzz_lib], dependencies : libm)
    # -runs=0: execute every corpus file once, no mutation (the 60 s
    # fuzzing is tools/ci/60-fuzz.sh)
    test('fuzz_' + t + ' corpus replay', exe, args : ['-runs=0', seeds], suite : 'fuzz',
      timeout : 120)
  else
    exe = executable('fuzz_' + t, 'fuzz_@0@.c'.format(t), 'standalone_main.c',
      include_directories : fuzz_inc,
      dependencies : (t == 'sidecar' ? [mmg_rec_dep] : []) + [mmg_cal_static_dep])
    test('fuzz_' + t + ' corpus replay', exe, args : [seeds], suite : 'fuzz', timeout : 300)
  endif
endforeach

# Seed generator: `ninja -C build fuzz-corpus` rewrites fuzz/corpus/.
if not get_option('fuzzing')
  gen_corpus = executable('gen_corpus', 'gen_corpus.c', include_directories : fuzz_inc,
    c_args : have_rec ? ['-DMMG_FUZZ_HAVE_REC'] : [],
    dependencies : (have_rec ? [mmg_rec_dep] : []) + [mmg_cal_static_dep], build_by_default : false)
  run_target('fuzz-corpus', command : [gen_corpus, meson.current_source_dir() / 'corpus'])
endif

# ---- tests/robust (issue 6): registered here, in a file this issue owns;
# equivalently `subdir('robust')` at the end of tests/meson.build with these
# lines moved to tests/robust/meson.build.
if get_option('tests') and not get_option('fuzzing')
  robust_dir = meson.project_source_root() / 'tests' / 'robust'
  thread_dep = dependency('threads')

  # Every public function's bad inputs (docs/robustness.md); static
  # libraries so that --wrap=malloc can make mmg_create's allocation fail.
  test('robustness', executable('test_robustness', '../tests/robust/test_robustness.c',
      include_directories : test_inc, dependencies : test_deps + [mmg_cal_static_dep],
      link_args : ['-Wl,--wrap=malloc']),
    suite : 'robust', timeout : 120)

  # Four threads, one handle each, against the serial run (run under TSan by
  # tools/ci/50-tsan.sh, suite 'threads').
  test('threads', executable('test_threads', '../tests/robust/test_threads.c',
      include_directories : test_inc, link_with : stream_io_lib,
      dependencies : test_deps + [synth_dep, mmg_cal_dep, thread_dep]),
    args : [short_stream], suite : ['robust', 'threads'], timeout : 300)

  # Long-run numerics of the regression sums: the full day (1.728e8 decimated
  # outputs) in plain builds, a tenth under sanitizers (docs/robustness.md
  # gives the extrapolation).
  longrun_n = get_option('b_sanitize') == 'none' ? '172800000' : '17280000'
  test('long-run sums', executable('test_longrun', '../tests/robust/test_longrun.c',
      include_directories : test_inc, dependencies : test_deps + [mmg_internal_dep]),
    args : [longrun_n], suite : 'robust', timeout : 600)

  # No global mutable state: no writable data symbol in any object of lib/.
  # Instrumented builds add their own globals, so plain builds only.
  if get_option('b_sanitize') == 'none' and not get_option('b_coverage')
    nm = find_program('nm', required : false)
    if nm.found()
      test('no global mutable state', find_program('sh'),
        args : [robust_dir / 'check_no_globals.sh', nm.full_path(), mmg_internal.full_path(),
                mmg_cal_internal.full_path()],
        depends : [mmg_internal, mmg_cal_internal], suite : 'robust')
    endif
  endif

  # Denormal throughput measurement (not a test: timings are not pass/fail
  # on a shared machine). Run build/fuzz/denormal-check.
  executable('denormal-check', '../tests/bench/denormal-check.c',
    include_directories : test_inc, dependencies : [mmg_static_dep, libm])
endif
