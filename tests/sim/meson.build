# Simulator tests (lib/sim). White-box tests link the cal + runtime
# internals; the runtime test uses the public shared libraries.
sim_test_inc = include_directories('../support')
sim_test_args = cc.get_supported_arguments(['-fcx-limited-range'])

foreach t : ['rng', 'eq7', 'eq4', 'eq3', 'noise', 'api']
  test('sim ' + t, executable('test_sim_' + t, 'test_sim_' + t + '.c',
      include_directories : sim_test_inc, c_args : sim_test_args,
      dependencies : [cmocka_dep, mmg_cal_internal_dep, synth_dep]),
    suite : 'sim', timeout : 120)
endforeach

# end to end through the public shared libraries
test('sim runtime', executable('test_sim_runtime', 'test_sim_runtime.c',
    include_directories : sim_test_inc, dependencies : [cmocka_dep, mmg_cal_dep]),
  suite : 'sim', timeout : 120)

# The committed ziggurat tables are what their generator makes (Python
# standard library only; ~3 s). Its own suite, so that a valgrind run of
# the 'sim' suite does not wrap the Python interpreter.
sim_py = find_program('python3', required : false)
if sim_py.found()
  test('sim ziggurat tables up to date', sim_py,
    args : [files('../../lib/sim/gen_ziggurat.py'), '--check',
            files('../../lib/sim/rng_tables.h')],
    suite : 'generated', timeout : 120)
endif
