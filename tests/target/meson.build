# Target tests (issue 10): the runtime on a bare-metal Cortex-M under QEMU,
# and the same test program on the host for the host/target comparison.
#
# Cross (cross/cortex-m7.ini, cross/cortex-m4f.ini; host_machine.system()
# is 'none'): the firmware images, the QEMU test and the nm/link check.
# Native (-Druntime_only=true, or `subdir('tests/target')` in the host
# branch of the top-level meson.build): the host build of the test program.
# tools/target-test.sh drives both and compares their values.

tt_sources = files('main.c', 'tp.c', 'gen.c', 't_config.c', 't_nco.c', 't_create.c',
  't_inside.c', 't_e2e.c', 't_bench.c')
tt_inc = [inc, libinc] # libinc: white-box tests (dsp/nco.h, core/internal.h)
tt_args = ['-DMMG_STATIC']

if meson.is_cross_build() and host_machine.system() == 'none'
  ld_script = meson.current_source_dir() / 'mps2.ld'
  # The allocator does not exist for these images: every entry point is
  # wrapped to an undefined __wrap_ symbol, so a surviving reference is a
  # link error (the proof that mmg_create_in never allocates), and
  # --gc-sections drops what is not reachable (mmg_create's malloc call).
  no_heap = []
  foreach f : ['malloc', 'free', 'calloc', 'realloc', '_malloc_r', '_free_r', '_calloc_r',
               '_realloc_r', '_sbrk', '_sbrk_r']
    no_heap += '-Wl,--wrap=' + f
  endforeach
  # (not filtered through get_supported_link_arguments: meson's probe
  # program is an ordinary newlib one, which does use the heap)
  fw_link = ['-T' + ld_script, '-Wl,--gc-sections'] + no_heap
  fw_link += cc.get_supported_link_arguments('-Wl,--no-warn-rwx-segments')
  fw_startup = files('startup.S', 'semihost.c')
  cpu = host_machine.cpu()

  tt_image = executable('mmg-target-test.elf', tt_sources, 'tp_io_target.c', fw_startup,
    include_directories : tt_inc,
    c_args : tt_args + ['-DTP_PLATFORM="@0@"'.format(cpu)],
    link_with : mmg_lib.get_static_lib(),
    link_args : fw_link + ['-Wl,-Map=' + meson.current_build_dir() / 'mmg-target-test.map'],
    link_depends : files('mps2.ld'),
    dependencies : libm)
  tt_minimal = executable('mmg-minimal.elf', 'minimal.c', fw_startup,
    include_directories : inc,
    c_args : tt_args,
    link_with : mmg_lib.get_static_lib(),
    link_args : fw_link + ['-Wl,-Map=' + meson.current_build_dir() / 'mmg-minimal.map'],
    link_depends : files('mps2.ld'),
    dependencies : libm)
  tt_baseline = executable('mmg-baseline.elf', 'minimal.c', fw_startup,
    include_directories : inc,
    c_args : tt_args + ['-DMINIMAL_BASELINE'],
    link_args : fw_link,
    link_depends : files('mps2.ld'))

  qemu = find_program('qemu-system-arm', required : false)
  machine = meson.get_external_property('mmg_qemu_machine', 'mps2-an500')
  # -icount shift=0: one instruction = 1 ns of virtual time, which turns
  # the board timer into an instruction counter (t_bench.c)
  qemu_args = ['-M', machine, '-nographic', '-monitor', 'none', '-serial', 'none',
    '-semihosting-config', 'enable=on,target=native', '-icount', 'shift=0', '-kernel']
  if qemu.found()
    test('target-image-' + cpu, qemu, args : qemu_args + [tt_image],
      timeout : 600, suite : 'target')
    test('target-minimal-' + cpu, qemu, args : qemu_args + [tt_minimal],
      timeout : 60, suite : 'target')
  else
    warning('qemu-system-arm not found: the target image is built but not run')
  endif

  nm = find_program('nm')
  objdump = find_program('objdump')
  test('nm-check-' + cpu, find_program('nm-check.sh'),
    args : [nm.full_path(), objdump.full_path(), mmg_lib.get_static_lib(), tt_image]
      + cc.cmd_array() + get_option('c_args'),
    suite : 'target')
elif not meson.is_cross_build()
  tt_host = executable('mmg-target-test', tt_sources, 'tp_io_host.c', 'compare.c',
    include_directories : tt_inc,
    c_args : tt_args + ['-DTP_HOST'],
    link_with : mmg_lib.get_static_lib(),
    dependencies : libm)
  test('target-host', tt_host, timeout : 120, suite : 'target')
  # not a test: the single-precision study of docs/embedded.md
  executable('mmg-float-study', 'float_study.c', 'gen.c',
    include_directories : tt_inc,
    c_args : tt_args,
    link_with : mmg_lib.get_static_lib(),
    dependencies : libm)
endif
