# Command-line tools (installed). The demo is the README's first command.
if sim_sources.length() > 0
  mmg_demo = executable('mmg-demo', 'src/mmg-demo.c',
    dependencies : [mmg_cal_dep], install : true)
  test('mmg-demo --help', mmg_demo, args : ['--help'], suite : 'tools')
  test('mmg-demo (5 s)', mmg_demo, args : ['--seconds', '5'], suite : 'tools')
endif
