/* Creation in caller memory (mmg_create_in): argument errors, the exact
 * footprint, nothing written past it, two handles side by side, chunking
 * and reset giving identical bits. The image links without any heap
 * (nm-check.sh), so this path cannot have allocated. */
#include <string.h>

#include "gen.h"
#include "mmg/mmg.h"
#include "tp.h"

#define ARENA 24576 /* host footprints are larger (64-bit pointers, size_t) */
#define CANARY 0xa5u

static _Alignas(MMG_ALIGNMENT) unsigned char arena[ARENA];
static double block[6000];

static size_t align_up(size_t n) { return (n + (MMG_ALIGNMENT - 1)) & ~(size_t)(MMG_ALIGNMENT - 1); }

static int untouched(size_t from)
{
    size_t i;
    for (i = from; i < ARENA; i++)
        if (arena[i] != CANARY)
            return 0;
    return 1;
}

/* read all ring outputs into buf (cap entries); returns the count */
static size_t drain(mmg *h, mmg_output *buf, size_t cap)
{
    size_t n = 0, got = 0;
    while (n < cap && mmg_read_output(h, buf + n, cap - n, &got) == MMG_OK && got)
        n += got;
    return n;
}

void t_create(void)
{
    mmg_config c, bad;
    mmg *h = NULL, *h2 = NULL;
    size_t fp, fp2, i, n1, n2;
    mmg_output o1[140], o2[140];
    mmg_azimuth a;
    tg_params gp;
    tg_gen g;
    int rc, ok;

    mmg_config_init(&c);
    fp = mmg_footprint(&c);
    tp_check(fp > sizeof(void *) && fp % MMG_ALIGNMENT == 0 && fp <= ARENA / 3,
             "create: footprint of the default profile");
    tp_puts("I footprint(default) = ");
    tp_put_uint(fp);
    tp_puts(" bytes (goal <= 4096: ");
    tp_puts(fp <= 4096 ? "met)\n" : "MISSED)\n");
    tp_check(mmg_footprint(NULL) == 0, "create: footprint(NULL) = 0");

    memset(arena, CANARY, sizeof(arena));
    h = (mmg *)arena;
    tp_check(mmg_create_in(NULL, ARENA, &c, &h) == MMG_E_NULL && h == NULL,
             "create: NULL memory -> MMG_E_NULL, *out = NULL");
    tp_check(mmg_create_in(arena, ARENA, NULL, &h) == MMG_E_NULL, "create: NULL config");
    tp_check(mmg_create_in(arena, ARENA, &c, NULL) == MMG_E_NULL, "create: NULL out");
    tp_check(mmg_create_in(arena + 8, ARENA - 8, &c, &h) == MMG_E_ALIGN && h == NULL,
             "create: misaligned memory -> MMG_E_ALIGN");
    tp_check(mmg_create_in(arena, fp - 1, &c, &h) == MMG_E_BUFFER && h == NULL,
             "create: footprint - 1 bytes -> MMG_E_BUFFER");
    bad = c;
    bad.sense_q = -1.0;
    tp_check(mmg_create_in(arena, ARENA, &bad, &h) == MMG_E_CONFIG, "create: invalid config");
    bad = c;
    bad.pump_depth = 0.01;
    tp_check(mmg_create_in(arena, ARENA, &bad, &h) == MMG_E_THRESHOLD,
             "create: pump above threshold");
    bad = c;
    bad.struct_size = 3;
    tp_check(mmg_create_in(arena, ARENA, &bad, &h) == MMG_E_STRUCT_SIZE, "create: struct_size 3");
    tp_check(untouched(0), "create: failed calls wrote nothing");

    rc = mmg_create_in(arena, fp, &c, &h);
    tp_check(rc == MMG_OK && h == (mmg *)arena, "create: in exactly footprint bytes");

    /* a short stream: exercises the whole streaming path */
    memset(&gp, 0, sizeof(gp));
    gp.dev = c;
    gp.phase_den = 200000;
    gp.heading_rad = 0.3;
    gp.quad_rad_s = 3e-4;
    gp.sigma = 0.01;
    gp.seed = 7;
    ok = tg_init(&g, &gp) == 0;
    tg_generate(&g, block, 6000);
    ok &= mmg_feed_samples_f64(h, block, 6000) == MMG_OK;
    a.struct_size = sizeof(a);
    ok &= mmg_get_azimuth(h, &a) == MMG_OK && a.samples == 6000 && a.rejected == 0;
    ok &= mmg_set_position(h, 0.5) == MMG_OK && mmg_reset(h) == MMG_OK;
    tp_check(ok, "create: feed, get_azimuth, set_position, reset in caller memory");
    tp_check(untouched(fp), "create: nothing written past the footprint");
#ifdef TP_HOST
    /* Not on target: mmg_destroy references free() (for heap handles), and
     * the image links with the heap trapped. */
    mmg_destroy(h); /* caller memory: does nothing, frees nothing */
    tp_check(untouched(fp), "create: destroy of a caller-memory handle is harmless");
#endif

    /* two handles side by side with an output ring; one fed in one call,
     * the other in chunks of 7 samples: outputs must be bit-identical */
    c.output_ring = 128;
    fp2 = mmg_footprint(&c);
    memset(arena, CANARY, sizeof(arena));
    ok = fp2 > fp && 2 * align_up(fp2) <= ARENA;
    ok &= mmg_create_in(arena, fp2, &c, &h) == MMG_OK;
    ok &= mmg_create_in(arena + align_up(fp2), fp2, &c, &h2) == MMG_OK;
    tp_check(ok, "create: two ring handles side by side");
    if (!ok)
        return;
    mmg_feed_samples_f64(h, block, 6000);
    for (i = 0; i < 6000; i += 7)
        mmg_feed_samples_f64(h2, block + i, i + 7 <= 6000 ? 7 : 6000 - i);
    n1 = drain(h, o1, 140);
    n2 = drain(h2, o2, 140);
    tp_check(n1 == 120 && n2 == 120 && memcmp(o1, o2, n1 * sizeof(o1[0])) == 0,
             "create: chunking 1 x 6000 vs 7-sample chunks: bit-identical outputs");
    /* reset, refeed: same bits as the fresh handle */
    mmg_reset(h2);
    mmg_feed_samples_f64(h2, block, 6000);
    n2 = drain(h2, o2, 140);
    tp_check(n2 == 120 && memcmp(o1, o2, n1 * sizeof(o1[0])) == 0,
             "create: reset then refeed: bit-identical to a fresh handle");
    tp_check(untouched(align_up(fp2) + fp2), "create: second handle stays in its bytes");
    tp_value("create.ring.z_re[119]", o1[119].z_re, "1e-12");
    tp_value("create.ring.z_im[119]", o1[119].z_im, "1e-12");
    tp_value_hash("gen.short.hash", g.hash);
}
