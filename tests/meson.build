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
