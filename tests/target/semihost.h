/* Semihosting console of the target images (semihost.c). */
#ifndef MMG_TARGET_SEMIHOST_H
#define MMG_TARGET_SEMIHOST_H

#include <stddef.h>
#include <stdint.h>

/* Write n bytes to the semihosting console (QEMU: its stdout). */
void semihost_write(const char *s, size_t n);

/* SYS_HEAPINFO: heap base, heap limit, stack base (top), stack limit, as
 * the debugger/QEMU reports them; newlib's crt0 moves SP to the stack base
 * (QEMU AN500: 0x61000000, the top of the 16 MiB PSRAM). */
void semihost_heapinfo(uintptr_t info[4]);

#endif
