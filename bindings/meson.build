# Python (ctypes) and Rust bindings over the stable C ABI, and their tests.
#
#   meson test -C <builddir> --suite python     pytest on bindings/python/tests
#   meson test -C <builddir> --suite rust       cargo test --offline in bindings/rust
#   meson test -C <builddir> --suite bindings   C = Python = Rust bit-identity, README examples
#
# Both bindings use the build tree's libraries: Python through MMG_LIBRARY /
# MMG_CAL_LIBRARY, Rust through pkg-config on meson-uninstalled/ (plus an
# rpath that its build scripts emit).
if not is_variable('mmg_cal_lib')
  subdir_done()
endif

# C helpers: struct layouts and constants as compiled from the headers
# (drift guard), and the C reference replay of the bit-identity test.
bind_layout = executable('mmg-bind-layout', 'c/layout.c',
  include_directories : inc, install : false)
bind_replay = executable('mmg-bind-replay', 'c/replay.c',
  dependencies : mmg_dep, install : false)

sh = find_program('sh')
sanitized = get_option('b_sanitize') != 'none'
asan = get_option('b_sanitize').contains('address')

# -- Python -------------------------------------------------------------------
# find_installation() without a name is the interpreter running meson
# (/usr/bin/python3 on Debian): a pyenv shim first on PATH has no pytest.
py = import('python').find_installation(modules : ['pytest'], required : false)
py_vars = {
  'MMG_LIBRARY' : mmg_lib.get_shared_lib().full_path(),
  'MMG_CAL_LIBRARY' : mmg_cal_lib.get_shared_lib().full_path(),
  'MMG_BIND_LAYOUT' : bind_layout.full_path(),
  'MMG_BIND_REPLAY' : bind_replay.full_path(),
  'PYTHONDONTWRITEBYTECODE' : '1',
  'MPLBACKEND' : 'Agg',
  'MPLCONFIGDIR' : meson.current_build_dir() / 'mplconfig',
}
if asan
  # python itself is not instrumented: the ASan runtime must come first
  asan_rt = cc.get_id() == 'clang' ? 'libclang_rt.asan-x86_64.so' : 'libasan.so'
  py_vars += {
    'LD_PRELOAD' : run_command(cc.cmd_array(), '-print-file-name=' + asan_rt,
                               check : true).stdout().strip(),
    'ASAN_OPTIONS' : 'detect_leaks=0:halt_on_error=1:abort_on_error=1',
  }
endif
py_env = environment(py_vars)
py_deps = [mmg_lib.get_shared_lib(), mmg_cal_lib.get_shared_lib(), bind_layout, bind_replay]

if py.found()
  test('python binding', py,
    args : ['-m', 'pytest', '-q', '-p', 'no:cacheprovider', '-rs',
            meson.current_source_dir() / 'python' / 'tests'],
    env : py_env, depends : py_deps,
    workdir : meson.current_source_dir() / 'python',
    suite : 'python', timeout : 300)
else
  test('python binding', sh, args : ['-c', 'echo "SKIP: no python3 with pytest"; exit 77'],
    suite : 'python')
endif

# -- Rust ---------------------------------------------------------------------
# cargo from PATH, else rustup's ~/.cargo/bin (tools/dev.sh installs Debian's).
home = run_command(sh, '-c', 'printf %s "$HOME"', check : false).stdout()
cargo = find_program('cargo', required : false,
  dirs : home != '' ? [home / '.cargo' / 'bin'] : [])
rs_vars = {
  'PKG_CONFIG_PATH' : meson.project_build_root() / 'meson-uninstalled',
  'CARGO_TARGET_DIR' : meson.current_build_dir() / 'cargo-target',
  'CARGO_TERM_COLOR' : 'never',
  'CC' : cc.cmd_array()[-1],
}
rs_env = environment(rs_vars)
rs_manifest = meson.current_source_dir() / 'rust' / 'Cargo.toml'
rust_ok = cargo.found() and not sanitized
if rust_ok
  test('rust binding', cargo,
    args : ['test', '--offline', '--workspace', '--no-fail-fast', '--manifest-path', rs_manifest],
    env : rs_env, depends : [mmg_lib.get_shared_lib(), mmg_cal_lib.get_shared_lib()],
    suite : 'rust', timeout : 600)
else
  test('rust binding', sh,
    args : ['-c', 'echo "SKIP: @0@"; exit 77'.format(
      sanitized ? 'not run in sanitizer builds' : 'cargo not found')],
    suite : 'rust')
endif

# -- both: bit-identity and the README examples -------------------------------
both_env = environment(py_vars + rs_vars)
cargo_arg = rust_ok ? cargo.full_path() : ''
if py.found()
  test('bindings C = Python = Rust (bit-identical)', py,
    args : [meson.current_source_dir() / 'tests' / 'crosslang.py',
            '--c-replay', bind_replay.full_path(), '--cargo', cargo_arg,
            '--manifest', rs_manifest],
    env : both_env, depends : py_deps,
    suite : 'bindings', timeout : 600)
  test('bindings README examples', py,
    args : [meson.current_source_dir() / 'tests' / 'readme_examples.py',
            '--readme', meson.current_source_dir() / 'README.md', '--cargo', cargo_arg,
            '--crate', meson.current_source_dir() / 'rust' / 'mmg',
            '--workdir', meson.current_build_dir() / 'readme-rust'],
    env : both_env, depends : py_deps,
    suite : 'bindings', timeout : 600)
endif
