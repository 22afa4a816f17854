# API reference (Doxygen). Undocumented public symbols, parameters or
# return values are errors: the 'doxygen warnings' test fails on any.
doxygen = find_program('doxygen', required : false)
if doxygen.found()
  doxy_conf = configuration_data()
  doxy_conf.set('VERSION', meson.project_version())
  doxy_conf.set('TOP_SRCDIR', meson.project_source_root())
  doxy_conf.set('OUTPUT_DIR', meson.current_build_dir())
  doxy_conf.set('WARN_AS_ERROR', 'FAIL_ON_WARNINGS')
  doxyfile = configure_file(input : 'Doxyfile.in', output : 'Doxyfile', configuration : doxy_conf)
  docs_html = custom_target('doxygen-html',
    input : [doxyfile, files('../include/mmg/mmg.h', '../include/mmg/cal.h', '../include/mmg/sim.h')],
    output : 'html', command : [doxygen, doxyfile],
    build_by_default : false, install : false)
  alias_target('docs', docs_html)
  test('doxygen warnings', doxygen, args : [doxyfile], workdir : meson.current_build_dir(),
    suite : 'docs')
endif

# Every code block of README.md and docs/*.md compiles and runs, or is
# marked as not run (tests/docs/check_code_blocks.py says how).
docs_py = import('python').find_installation(required : false)
if docs_py.found() and get_option('b_sanitize') == 'none'
  test('documentation code blocks', docs_py,
    args : [files('../tests/docs/check_code_blocks.py'), meson.project_source_root(),
            meson.project_source_root() / 'include', meson.project_build_root() / 'lib',
            meson.project_build_root() / 'lib' / 'cal', cc.cmd_array()[0]],
    depends : [mmg_lib.get_shared_lib(), mmg_cal_lib.get_shared_lib()],
    suite : 'docs', timeout : 300)
endif

# The API reference's examples (compiled and run) and the documentation
# pictures (regenerated into a temporary directory): docs/examples, docs/figures.
subdir('examples')
subdir('figures')
