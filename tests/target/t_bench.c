/* Instruction counts on the target, under QEMU -icount shift=0: the
 * virtual clock then advances 1 ns per executed instruction, so a timer
 * tick is a fixed number of instructions. We measure that number with a
 * loop of known length instead of trusting the board's timer clock.
 * QEMU is not cycle-accurate: these are instruction counts, not cycles. */
#include <string.h>

#include "gen.h"
#include "mmg/mmg.h"
#include "tp.h"
#include "tp_stats.h"

#if defined(__arm__)
#define BLK 5000
#define REPEAT 40

static _Alignas(MMG_ALIGNMENT) unsigned char mem[24576];
static double dbl[BLK];
static float flt[BLK];

/* exactly 2 instructions per iteration (subs, bne) */
static void spin(uint32_t n) { __asm__ volatile("1: subs %0, %0, #1\n\tbne 1b" : "+r"(n) : : "cc"); }

static void line(const char *what, double v, int dec, const char *unit)
{
    tp_puts("I ");
    tp_puts(what);
    tp_puts(": ");
    tp_put_fix(v, dec);
    tp_puts(unit);
    tp_nl();
}
#endif

void t_bench(void)
{
#if defined(__arm__)
    const double spin_instr = 2.0 * 4000000.0;
    double ipt, per_feed, per_total_minus_gen, per_gen, per_f32, per_f64, per_az, per_create;
    uintptr_t st_create, st_feed, st_az;
    uint32_t t0, t1;
    mmg_config c;
    mmg *h = NULL;
    mmg_azimuth a;
    tg_params gp;
    tg_gen g;
    int i;

    t0 = tp_ticks();
    spin(4000000u);
    t1 = tp_ticks();
    ipt = t1 != t0 ? spin_instr / (double)(t1 - t0) : 0.0;
    line("bench: instructions per timer tick (calibrated; 40 at 25 MHz with -icount shift=0)", ipt,
         3, "");
    if (!(ipt > 30.0 && ipt < 50.0))
        tp_puts("I bench: timer ratio is not the -icount shift=0 value: the figures below are "
                "not instruction counts\n");

    /* the long end-to-end stream: feed cost two ways */
    {
        const tp_stats *s = &tp_e2e_stats;
        double n = (double)s->samples;
        per_gen = (double)s->gen_ticks * ipt / n;
        per_feed = (double)s->feed_ticks * ipt / n;
        per_total_minus_gen = ((double)s->total_ticks - (double)s->gen_ticks) * ipt / n;
        line("bench: e2e stream samples", n, 0, "");
        line("bench: generator instructions/sample", per_gen, 1, "");
        line("bench: (generator+feed) - generator, instructions/sample", per_total_minus_gen, 1, "");
        line("bench: mmg_feed_samples_f64 alone, instructions/sample", per_feed, 1, "");
    }

    /* steady feeding of a fixed block, f64 and f32 (the cost does not
     * depend on the values) */
    mmg_config_init(&c);
    tp_stack_mark();
    t0 = tp_ticks();
    mmg_create_in(mem, sizeof(mem), &c, &h);
    t1 = tp_ticks();
    st_create = tp_stack_depth();
    per_create = (double)(t1 - t0) * ipt;
    memset(&gp, 0, sizeof(gp));
    gp.dev = c;
    gp.phase_den = 200000;
    gp.heading_rad = 0.5;
    gp.sigma = 0.002;
    gp.seed = 3;
    tg_init(&g, &gp);
    tg_generate(&g, dbl, BLK);
    for (i = 0; i < BLK; i++)
        flt[i] = (float)dbl[i];
    tp_stack_mark();
    t0 = tp_ticks();
    for (i = 0; i < REPEAT; i++)
        mmg_feed_samples_f64(h, dbl, BLK);
    t1 = tp_ticks();
    st_feed = tp_stack_depth();
    per_f64 = (double)(t1 - t0) * ipt / (REPEAT * (double)BLK);
    t0 = tp_ticks();
    for (i = 0; i < REPEAT; i++)
        mmg_feed_samples(h, flt, BLK);
    t1 = tp_ticks();
    per_f32 = (double)(t1 - t0) * ipt / (REPEAT * (double)BLK);
    a.struct_size = sizeof(a);
    tp_stack_mark();
    t0 = tp_ticks();
    for (i = 0; i < 10; i++)
        mmg_get_azimuth(h, &a);
    t1 = tp_ticks();
    st_az = tp_stack_depth();
    per_az = (double)(t1 - t0) * ipt / 10.0;

    line("bench: mmg_feed_samples_f64, fixed block, instructions/sample", per_f64, 1, "");
    line("bench: mmg_feed_samples (float), fixed block, instructions/sample", per_f32, 1, "");
    line("bench: mmg_get_azimuth, instructions/call", per_az, 0, "");
    line("bench: mmg_create_in (default profile), instructions", per_create, 0, "");
    line("bench: footprint(default), bytes", (double)mmg_footprint(&c), 0, "");
    line("bench: stack high-water mark of the whole test, bytes", (double)tp_stack_used, 0, "");
    line("bench: stack depth of mmg_create_in, bytes", (double)st_create, 0, "");
    line("bench: stack depth of mmg_feed_samples_f64, bytes", (double)st_feed, 0, "");
    line("bench: stack depth of mmg_get_azimuth, bytes", (double)st_az, 0, "");
#if defined(__ARM_FP) && (__ARM_FP & 8)
    /* double-precision FPU (Cortex-M7): the goal applies */
    line("bench: CPU load at 100 kHz on a 400 MHz Cortex-M7 at 1 instruction/cycle, %",
         per_feed * 100000.0 / 400e6 * 100.0, 2, "");
    tp_puts(per_feed <= 80.0 ? "I bench: goal <= 80 instructions/sample: met\n"
                             : "I bench: goal <= 80 instructions/sample: MISSED\n");
#else
    /* no double-precision FPU (Cortex-M4F): every double operation is a
     * libgcc call (__aeabi_dmul, __aeabi_dadd, ...) */
    line("bench: CPU load at 100 kHz on a 168 MHz Cortex-M4F at 1 instruction/cycle, %",
         per_feed * 100000.0 / 168e6 * 100.0, 1, "");
    line("bench: CPU load at 100 kHz on a 240 MHz Cortex-M4F at 1 instruction/cycle, %",
         per_feed * 100000.0 / 240e6 * 100.0, 1, "");
#endif
    tp_check(per_feed > 0.0, "bench: feed cost measured");
#else
    tp_puts("I bench: no instruction timer on this platform\n");
#endif
}
