# Tests of the command-line tools (issue 4). Suite 'tools' is short (a few
# seconds of data per run) and also runs under valgrind in CI; 'tools-long'
# has the 30 s-per-position round trips and the ARW-against-theory check.
#
# The multi-run tests are tools_test.py (standard library only) run with
# /usr/bin/python3 (the first python3 on PATH may be a pyenv without the
# Debian packages). Under `meson test --wrap=valgrind` the script runs the
# tools under valgrind too (see its header).
tools_dir = meson.current_build_dir() / '..'
tool_exes = [mmg_sim_exe, mmg_azimuth_exe, mmg_cal_exe, mmg_allan_exe]

foreach t : [['mmg-sim', mmg_sim_exe], ['mmg-azimuth', mmg_azimuth_exe], ['mmg-cal', mmg_cal_exe],
             ['mmg-allan', mmg_allan_exe]]
  test(t[0] + ' --help', t[1], args : ['--help'], suite : 'tools')
endforeach

test('allan slopes (white -1/2, random walk +1/2)',
  executable('test_allan', 'test_allan.c', dependencies : [mmg_tools_dep]),
  suite : 'tools', timeout : 120)
test('sidecar and JSON parser',
  executable('test_sidecar', 'test_sidecar.c', dependencies : [mmg_tools_dep]),
  suite : 'tools', timeout : 120)

py3 = find_program('/usr/bin/python3', 'python3', required : false)
if py3.found()
  # the tests run `pyrun python3 script ...`: under --wrap=valgrind the tools
  # are then checked by valgrind and the interpreter is not (see pyrun.c)
  pyrun = executable('pyrun', 'pyrun.c')
  tt = [py3.full_path(), files('tools_test.py')]
  fig4 = [py3.full_path(), files('../../docs/figures/figure4.py')]
  # round trips: mmg-sim -> mmg-azimuth within 3 sigma of the truth
  short = {
    'round trip, 1 position (4 s)' : ['--heading', '30', '--duration', '4', '--noise', '0.005',
                                      '--quadrature', '10', '--feedthrough', '0.02,0.01', '--seed', '5'],
    'round trip, 2 positions (2 x 3 s)' : ['--heading', '40', '--positions', '0,90', '--dwell', '3',
                                           '--noise', '0.005', '--quadrature', '10', '--seed', '6'],
    'round trip, 4 positions (4 x 3 s, bias)' : ['--heading', '137', '--positions', '0,90,180,270',
                                                 '--dwell', '3', '--noise', '0.005', '--quadrature', '10',
                                                 '--bias', '0.5', '--seed', '7'],
  }
  long = {
    'round trip, 1 position (60 s)' : ['--heading', '30', '--duration', '60', '--noise', '0.01',
                                       '--quadrature', '10', '--feedthrough', '0.02,0.01', '--seed', '1'],
    'round trip, 2 positions (2 x 30 s)' : ['--heading', '40', '--positions', '0,90', '--dwell', '30',
                                            '--noise', '0.01', '--quadrature', '10', '--seed', '2'],
    'round trip, 4 positions (4 x 30 s, bias)' : ['--heading', '137', '--positions', '0,90,180,270',
                                                  '--dwell', '30', '--noise', '0.01', '--quadrature', '10',
                                                  '--bias', '0.5', '--seed', '3'],
  }
  foreach name, a : short
    test(name, pyrun, args : tt + ['--tools', tools_dir, 'roundtrip', name] + a,
      depends : tool_exes + [pyrun], suite : 'tools', timeout : 300)
  endforeach
  foreach name, a : long
    test(name, pyrun, args : tt + ['--tools', tools_dir, 'roundtrip', name] + a,
      depends : tool_exes + [pyrun], suite : 'tools-long', timeout : 600)
  endforeach
  test('f32, CSV, stdin and pipe agree', pyrun, args : tt + ['--tools', tools_dir, 'formats'],
    depends : tool_exes + [pyrun], suite : 'tools', timeout : 300)
  test('mmg-azimuth malformed recordings', pyrun, args : tt + ['--tools', tools_dir, 'malformed'],
    depends : tool_exes + [pyrun], suite : 'tools', protocol : 'tap', timeout : 900)
  test('mmg-cal build/show/check and corrupt tables', pyrun, args : tt + ['--tools', tools_dir, 'cal'],
    depends : tool_exes + [pyrun], suite : 'tools', protocol : 'tap', timeout : 900)
  # mmg-cal fit: the recommended procedure (10 s per segment) on an
  # off-nominal device, the table it writes, and bad plans and recordings
  test('mmg-cal fit (procedure, table, bad plans)', pyrun,
    args : [py3.full_path(), files('calfit_test.py'), '--tools', tools_dir, '--seconds', '10'],
    depends : tool_exes + [pyrun], suite : 'tools', protocol : 'tap', timeout : 900)
  test('mmg-allan --series slopes', pyrun, args : tt + ['--tools', tools_dir, 'allan-series'],
    depends : tool_exes + [pyrun], suite : 'tools', timeout : 300)
  test('mmg-allan ARW of the rate channel vs theory', pyrun, args : tt + ['--tools', tools_dir, 'allan'],
    depends : tool_exes + [pyrun], suite : 'tools-long', timeout : 600)
  # Figure 4: the properties need the standard library only; the rendering
  # needs matplotlib (exit 77 = skipped without it)
  # (8 s of data: three beat periods after the settling are plenty for a
  # noise-free centre, and keep the valgrind run short)
  test('figure 4 properties', pyrun, args : fig4 + ['--tools', tools_dir, '--check', '--seconds', '8'],
    depends : tool_exes + [pyrun], suite : 'tools', timeout : 600)
  # matplotlib under valgrind takes minutes: the rendering is 'tools-long'
  test('figure 4 render', pyrun,
    args : fig4 + ['--tools', tools_dir, '--out', meson.current_build_dir() / 'figure4-test.png'],
    depends : tool_exes + [pyrun], suite : 'tools-long', timeout : 600)
endif
