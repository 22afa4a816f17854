/* libmmg target test: config validation, NCO exactness, creation in
 * caller memory, end-to-end azimuth, instruction counts. The same program
 * runs on the emulated Cortex-M (semihosting; the exit status of main is
 * QEMU's) and on the host, where `--compare A B` also compares the V lines
 * of two logs (host vs target agreement). */
#include <stdint.h>
#include <string.h>

#include "tp.h"
#include "tp_stats.h"

#ifdef TP_HOST
int tp_compare(const char *a, const char *b);
#endif

uintptr_t tp_stack_used;

#if defined(__arm__)
#include "semihost.h"

/* Stack high-water mark: paint the unused stack below us with a pattern,
 * run everything, then find the deepest overwritten word. newlib's crt0
 * took SP from semihosting SYS_HEAPINFO, so the limit comes from there
 * (at most 64 KiB are painted). */
#define PAINT 0x5afe5afeu
#define PAINT_MAX 65536u
static uint32_t *paint_lo, *paint_top;

static void paint(void)
{
    uintptr_t sp, info[4], lo;
    uint32_t *p;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    semihost_heapinfo(info);
    sp = (sp - 128u) & ~(uintptr_t)3; /* leave our own frame alone */
    lo = sp - PAINT_MAX;
    if (info[3] > lo && info[3] < sp)
        lo = info[3];
    if (!(info[2] >= sp && info[2] - sp < 4096u))
        return; /* SP is not where SYS_HEAPINFO says: do not guess */
    paint_lo = (uint32_t *)((lo + 3u) & ~(uintptr_t)3);
    paint_top = (uint32_t *)info[2];
    for (p = paint_lo; (uintptr_t)p < sp; p++)
        *p = PAINT;
}

/* Per-call depth: repaint below the current SP, call, then measure from
 * that SP (within a few words: the marker's own frame). */
static uintptr_t mark_sp;

void tp_stack_mark(void)
{
    uintptr_t sp;
    uint32_t *p;
    __asm__ volatile("mov %0, sp" : "=r"(sp));
    if (!paint_lo)
        return;
    mark_sp = sp;
    for (p = paint_lo; (uintptr_t)p < sp - 64u; p++)
        *p = PAINT;
}

uintptr_t tp_stack_depth(void)
{
    uint32_t *p = paint_lo;
    if (!p || !mark_sp)
        return 0;
    while ((uintptr_t)p < mark_sp && *p == PAINT)
        p++;
    return mark_sp - (uintptr_t)p;
}

static void measure(void)
{
    uint32_t *p = paint_lo;
    if (!p)
        return;
    while (p < paint_top && *p == PAINT)
        p++;
    tp_stack_used = (uintptr_t)((unsigned char *)paint_top - (unsigned char *)p);
}
#else
void tp_stack_mark(void) {}
uintptr_t tp_stack_depth(void) { return 0; }
#endif

int main(int argc, char **argv)
{
#if defined(__arm__)
    paint();
#endif
#ifdef TP_HOST
    if (argc == 4 && strcmp(argv[1], "--compare") == 0)
        return tp_compare(argv[2], argv[3]);
#endif
    (void)argc;
    (void)argv;
    tp_puts("# libmmg target test on ");
    tp_puts(tp_platform());
    tp_nl();
    tp_timer_start();
    t_config();
    t_nco();
    t_create();
    t_inside();
    t_e2e();
#if defined(__arm__)
    measure();
#endif
    t_bench();
    return tp_summary();
}
