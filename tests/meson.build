# Unit and end-to-end tests (cmocka; `meson test` runs them all).
cmocka_dep = dependency('cmocka', version : '>=1.1.0')

# The independent synthetic-stream generator (tests/support/synth.c).
# C99 complex arithmetic without Annex G NaN recovery: faster, and exact
# enough for finite operands.
synth_lib = static_library('synth', 'support/synth.c',
  include_directories : [inc, include_directories('support')],
  c_args : cc.get_supported_arguments(['-fcx-limited-range']),
  dependencies : libm)
synth_dep = declare_dependency(link_with : synth_lib,
  include_directories : include_directories('support'), dependencies : libm)

subdir('sim')

stream_io_lib = static_library('stream_io', 'support/stream_io.c',
  include_directories : [inc, include_directories('support')], dependencies : synth_dep)
gen_stream = executable('gen_stream', 'gen_stream.c',
  include_directories : [inc, include_directories('support')],
  link_with : [stream_io_lib], dependencies : [synth_dep, mmg_static_dep])

e2e_streams = []
stream_dir = get_option('test_streams')
foreach s : ['single60', 'mc1', 'mc2', 'mc3', 'mc4', 'mc5', 'mc6', 'mc7', 'mc8', 'largeq',
             'largeq_clean', 'four', 'two', 'two_bias', 'maytag', 'fb5', 'fb10', 'detuned',
             'south', 'tilt', 'four_tilt', 'cleanm80', 'cleanm30', 'clean0', 'clean45', 'clean85',
             'drift', 'cal_on', 'cal_off', 'cal_use', 'short']
  if stream_dir != ''
    # sanitizer/valgrind builds reuse the streams of the plain build
    e2e_streams += stream_dir / s + '.stream'
  else
    e2e_streams += custom_target('stream_' + s, output : s + '.stream',
      command : [gen_stream, s, '@OUTPUT@'])
  endif
endforeach

test_inc = [inc, include_directories('support')]
test_deps = [cmocka_dep, libm]

test('e2e acceptance',
  executable('test_e2e', 'unit/test_e2e.c', include_directories : test_inc,
    link_with : stream_io_lib, dependencies : test_deps + [synth_dep, mmg_cal_dep]),
  args : e2e_streams, timeout : 600, suite : 'e2e')

# white-box unit tests: runtime internals (+ the independent generator)
complex_args = cc.get_supported_arguments(['-fcx-limited-range'])
foreach t : ['nco', 'filters', 'model', 'positions']
  test(t, executable('test_' + t, 'unit/test_' + t + '.c', include_directories : test_inc,
      c_args : complex_args, dependencies : test_deps + [mmg_internal_dep, synth_dep]),
    suite : 'unit', timeout : 300)
endforeach

# public-API tests, against the shared and the static library
foreach t : ['config']
  test(t, executable('test_' + t, 'unit/test_' + t + '.c', include_directories : test_inc,
      dependencies : test_deps + [mmg_dep]), suite : 'unit', timeout : 120)
  test(t + ' (static)', executable('test_' + t + '_static', 'unit/test_' + t + '.c',
      include_directories : test_inc, dependencies : test_deps + [mmg_static_dep]),
    suite : 'unit', timeout : 120)
endforeach

# stream semantics; static library so that --wrap sees the library's malloc calls
short_stream = e2e_streams[-1]
test('stream', executable('test_stream', 'unit/test_stream.c', include_directories : test_inc,
    link_with : stream_io_lib, dependencies : test_deps + [synth_dep, mmg_static_dep],
    link_args : ['-Wl,--wrap=malloc', '-Wl,--wrap=calloc', '-Wl,--wrap=realloc']),
  args : [short_stream], suite : 'unit', timeout : 300)

# the public headers as C99 -pedantic, C11 and C++
test('header c99', executable('header_c99', 'header/header_c.c', include_directories : inc,
    override_options : ['c_std=c99'], c_args : ['-pedantic-errors'],
    dependencies : [mmg_cal_dep]), suite : 'abi')
test('header c11', executable('header_c11', 'header/header_c.c', include_directories : inc,
    override_options : ['c_std=c11'], c_args : ['-pedantic-errors'],
    dependencies : [mmg_cal_dep]), suite : 'abi')
if add_languages('cpp', required : false, native : false)
  test('header c++', executable('header_cxx', 'header/header_cxx.cc', include_directories : inc,
      override_options : ['cpp_std=c++11'], dependencies : [mmg_dep]), suite : 'abi')
endif

sh = find_program('sh')
test('exported symbols (libmmg)', sh,
  args : [files('scripts/check_symbols.sh'), mmg_lib.get_shared_lib(),
          meson.project_source_root() / 'lib' / 'libmmg.map', 'mmg_'], suite : 'abi')
test('exported symbols (libmmg-cal)', sh,
  args : [files('scripts/check_symbols.sh'), mmg_cal_lib.get_shared_lib(),
          meson.project_source_root() / 'lib' / 'cal' / 'libmmg-cal.map', 'mmg_cal_', 'mmg_sim_'],
  suite : 'abi')
test('install + pkg-config', sh,
  args : [files('scripts/check_install.sh'), meson.project_build_root(), meson.project_source_root()],
  suite : 'abi', is_parallel : false, timeout : 120)

test('table', executable('test_table', 'unit/test_table.c', include_directories : test_inc,
    link_with : stream_io_lib, dependencies : test_deps + [synth_dep, mmg_cal_internal_dep]),
  args : [e2e_streams], suite : 'unit', timeout : 300)

test('fit', executable('test_fit', 'unit/test_fit.c', include_directories : test_inc,
    link_with : stream_io_lib, dependencies : test_deps + [synth_dep, mmg_cal_dep]),
  args : [e2e_streams], suite : 'unit', timeout : 300)

# the front end's vectorized block loops (portable and AVX2 builds) give the
# bits of its per-sample path (issue 7)
test('frontend_fast', executable('test_frontend_fast', 'unit/test_frontend_fast.c',
    include_directories : test_inc, dependencies : test_deps + [mmg_internal_dep]),
  suite : 'unit', timeout : 300)
