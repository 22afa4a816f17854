# ABI baselines (abidw XML of the -g builds of libmmg.so and libmmg-cal.so)
# and the check against them, suite 'abi'.
#   update:  ninja -C build abi-update   (then commit abi/*.abi with the map
#            files and the CHANGELOG entry)
# Additions in a new symbol-version node pass (--no-added-syms); anything
# else abidiff reports fails. Only builds with debug info are compared
# (without -g abidiff silently finds nothing), and only uninstrumented
# ones: the baseline is the plain build's view of the types.
abidw = find_program('abidw', required : false)
abidiff = find_program('abidiff', required : false)
readelf = find_program('readelf', required : false)
abi_hdrs = meson.project_source_root() / 'include'
abi_libs = [['libmmg', mmg_lib.get_shared_lib()], ['libmmg-cal', mmg_cal_lib.get_shared_lib()]]

if abidw.found()
  run_target('abi-update', command : [find_program('sh'), files('abi-update.sh'), abidw.full_path(),
    abi_hdrs, meson.current_source_dir(), mmg_lib.get_shared_lib(), mmg_cal_lib.get_shared_lib()])
endif

if abidiff.found() and readelf.found() and get_option('debug') and get_option('b_sanitize') == 'none'
  foreach l : abi_libs
    test('abi-check (' + l[0] + ')', find_program('sh'),
      args : [files('abi-check.sh'), abidiff.full_path(), readelf.full_path(),
              meson.current_source_dir() / l[0] + '.abi', l[1], abi_hdrs],
      depends : l[1], suite : 'abi')
  endforeach
endif
