project('mmg', 'c',
  version : '0.1.0',
  license : 'MIT',
  meson_version : '>=1.0.0',
  default_options : ['c_std=c11', 'warning_level=3', 'buildtype=debugoptimized'])

cc = meson.get_compiler('c')

# libtool-style ABI version of libmmg.so: SONAME libmmg.so.<soversion>.
# Bump soversion on any incompatible ABI change; additions keep it.
mmg_soversion = '0'
mmg_libversion = '0.1.0'

warning_args = cc.get_supported_arguments([
  '-Wconversion', '-Wshadow', '-Wstrict-prototypes', '-Wmissing-prototypes',
  '-Wvla', '-Wundef', '-Wformat=2', '-Wdouble-promotion', '-Wcast-qual'])
# Same rounding of every basic operation on every target (no FMA
# contraction): the chunking and cross-target tests compare bits.
fp_args = cc.get_supported_arguments(['-ffp-contract=off'])
add_project_arguments(warning_args + fp_args, language : 'c')

libm = cc.find_library('m', required : false)
inc = include_directories('include')
libinc = include_directories('lib')

# meson 1.0 does not set sanitizer options itself: make UBSan findings fail.
add_test_setup('default', is_default : true,
  env : ['UBSAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_stacktrace=1:print_summary=1',
         'ASAN_OPTIONS=halt_on_error=1:abort_on_error=1:print_summary=1:detect_leaks=1'])

subdir('lib')
if meson.is_cross_build() or get_option('runtime_only')
  # bare-metal / runtime-only builds: the runtime library and its target tests
  subdir('tests/target')
else
  subdir('bench') # simulator speed and the GSL comparison (GSL optional)
  subdir('tools')
  if get_option('tests')
    subdir('tests')
    subdir('tests/target') # the target test program, built for the host too
  endif
  subdir('fuzz')
  subdir('bindings')
  subdir('abi')
  subdir('docs')
endif
