/* Semihosting glue for newlib's crt0 (rdimon-crt0, --specs=rdimon.specs)
 * without rdimon's syscalls object.
 *
 * The images run newlib's own _start and exit through rdimon's _exit
 * (SYS_EXIT_EXTENDED, which carries main's return value to QEMU's exit
 * status). But rdimon's syscalls object, where initialise_monitor_handles()
 * and write() live, is a single section that calls newlib's __sinit, i.e.
 * stdio, which brings malloc/free with it. Defining here the three symbols
 * crt0 and _exit need from that object keeps it out of the link, so the
 * images have no heap at all (tests/target/nm-check.sh). */
#include <stdint.h>
#include <string.h>

#include "semihost.h"

#define SYS_OPEN 0x01
#define SYS_CLOSE 0x02
#define SYS_WRITE 0x05
#define SYS_READ 0x06
#define SYS_HEAPINFO 0x16

static int semihost(int op, void *args)
{
    register int r0 __asm__("r0") = op;
    register void *r1 __asm__("r1") = args;
    __asm__ volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

static int sh_open(const char *name, int mode)
{
    uintptr_t a[3];
    a[0] = (uintptr_t)name;
    a[1] = (uintptr_t)mode;
    a[2] = strlen(name);
    return semihost(SYS_OPEN, a);
}

static int console = -1;
static int exit_extended;

/* Called by newlib's crt0 before main (replaces rdimon's). ":tt" opened
 * for writing is the semihosting console; ":semihosting-features" tells
 * whether SYS_EXIT_EXTENDED (exit status for 32-bit guests) exists. */
void initialise_monitor_handles(void);
void initialise_monitor_handles(void)
{
    unsigned char f[5] = {0, 0, 0, 0, 0};
    uintptr_t a[3];
    int h;
    console = sh_open(":tt", 4 /* "w" */);
    h = sh_open(":semihosting-features", 0 /* "r" */);
    if (h >= 0) {
        a[0] = (uintptr_t)h;
        a[1] = (uintptr_t)f;
        a[2] = sizeof(f);
        if (semihost(SYS_READ, a) == 0 && f[0] == 'S' && f[1] == 'H' && f[2] == 'F' && f[3] == 'B')
            exit_extended = (int)(f[4] & 1u);
        a[0] = (uintptr_t)h;
        semihost(SYS_CLOSE, a);
    }
}

/* Asked by rdimon's _exit/_kill (replaces rdimon's). */
int _has_ext_exit_extended(void);
int _has_ext_exit_extended(void) { return exit_extended; }

/* crt0 stores the semihosting heap limit here; nothing uses it. */
void *__heap_limit;

void semihost_write(const char *s, size_t n)
{
    uintptr_t a[3];
    if (console < 0)
        return;
    a[0] = (uintptr_t)console;
    a[1] = (uintptr_t)s;
    a[2] = n;
    semihost(SYS_WRITE, a);
}


void semihost_heapinfo(uintptr_t info[4])
{
    uintptr_t block[4] = {0, 0, 0, 0};
    uintptr_t *p = block;
    int i;
    /* the argument is a pointer to a pointer to the 4-word block */
    semihost(SYS_HEAPINFO, &p);
    for (i = 0; i < 4; i++)
        info[i] = block[i];
}
