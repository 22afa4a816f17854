/* Fuzz target (a): arbitrary bytes become an mmg_config, which is then
 * checked, created (heap and caller memory), fed a little and destroyed.
 *
 * Input: byte 0 selects the mode.
 *   bit 0 set:   the remaining bytes overlay the struct (struct_size too);
 *   bit 0 clear: the remaining bytes are edit records applied to the
 *                default profile, so that the fuzzer explores the region
 *                near valid configurations (raw bytes almost never are);
 *   bit 1:       force struct_size to a known layout afterwards,
 *   bit 2:       ... the pinned old one (MMG_CONFIG_SIZE_V0) instead.
 * Edit record: selector byte (field), kind byte, then the value bytes.
 *
 * Invariants beyond not crashing:
 *   - return codes are the documented ones, and check/footprint/create/
 *     create_in agree on validity;
 *   - the reason text is NUL-terminated inside cap, empty on success;
 *   - a struct of the old (smaller) layout is read only up to its size
 *     (it is passed in an allocation of exactly that size: ASan sees any
 *     read beyond it);
 *   - get_azimuth succeeds on every created handle; heap and caller-memory
 *     handles, and a reset handle, give the same bits. */
#include <float.h>
#include <limits.h>

#include "fuzz_common.h"

#define CFG_V0 (offsetof(mmg_config, target_sigma_rad) + sizeof(double))
#define AZ_V0 (offsetof(mmg_azimuth, positions) + sizeof(unsigned))

typedef struct field {
    size_t off;
    int is_int;
} field;

#define D(name) {offsetof(mmg_config, name), 0}
#define I(name) {offsetof(mmg_config, name), 1}
static const field fields[] = {
    D(sample_rate_hz), D(drive_freq_hz), D(drive_phase_rad), D(sense_freq_hz), D(sense_q),
    D(pump_freq_hz), D(pump_depth), D(pump_phase_rad), D(scale_factor), D(latitude_rad),
    D(target_sigma_rad), D(position_settle_s), D(filter_cutoff_hz),
    I(method), I(filter_order), I(decimation), I(output_ring),
};
#undef D
#undef I
#define NFIELDS (sizeof(fields) / sizeof(fields[0]))

static double get_d(const mmg_config *c, size_t off)
{
    double v;
    memcpy(&v, (const unsigned char *)c + off, sizeof(v));
    return v;
}

static void set_d(mmg_config *c, size_t off, double v) { memcpy((unsigned char *)c + off, &v, sizeof(v)); }

static void set_i(mmg_config *c, size_t off, int v) { memcpy((unsigned char *)c + off, &v, sizeof(v)); }


static void edit(mmg_config *c, fz *f)
{
    static const double specials[] = {
        (double)NAN, (double)INFINITY, -(double)INFINITY, 0.0, -0.0, DBL_MIN, DBL_TRUE_MIN, DBL_MAX,
        -DBL_MAX, 1.0, -1.0, 1e30, 1e-30, 1e9, 4096.0, 0.5, 1e3, 3600.0, 1e-6, 1.5707963267948966,
    };
    static const int ispecials[] = {INT_MIN, INT_MAX, -1, 0, 1, 2, 3, 7, 8, 9, 4096, 4097,
                                    1 << 20, (1 << 20) + 1};
    unsigned sel = fz_u8(f) % (NFIELDS + 1);
    unsigned kind = fz_u8(f);
    if (sel == NFIELDS) { /* struct_size */
        static const size_t sizes[] = {0, CFG_V0, CFG_V0 - 1, CFG_V0 + 1, sizeof(mmg_config),
                                       sizeof(mmg_config) + 8, sizeof(mmg_config) - 8, SIZE_MAX};
        c->struct_size = kind & 0x80 ? (size_t)fz_u64(f) : sizes[kind % 8];
        return;
    }
    if (fields[sel].is_int) {
        int v;
        switch (kind % 3) {
        case 0: v = (int)fz_u32(f); break;
        case 1: v = (int)(int8_t)fz_u8(f); break;
        default: v = ispecials[fz_u8(f) % (sizeof(ispecials) / sizeof(ispecials[0]))]; break;
        }
        set_i(c, fields[sel].off, v);
        return;
    }
    {
        double cur = get_d(c, fields[sel].off), v;
        switch (kind % 6) {
        case 0: v = fz_f64(f); break;
        case 1: v = specials[fz_u8(f) % (sizeof(specials) / sizeof(specials[0]))]; break;
        case 2: v = cur * (1.0 + (double)(int8_t)fz_u8(f) / 64.0); break; /* near the default */
        case 3: v = ldexp(cur, (int)(int8_t)fz_u8(f) / 4); break;         /* orders of magnitude */
        case 4: {                                                           /* a few ulps off */
            int k = (int8_t)fz_u8(f);
            v = cur;
            while (k > 0 && isfinite(v))
                v = nextafter(v, (double)INFINITY), k--;
            while (k < 0 && isfinite(v))
                v = nextafter(v, -(double)INFINITY), k++;
            break;
        }
        default: { /* relative to another field: bounds like f_s >= 4·drive, pump ≈ 2·drive */
            unsigned other = fz_u8(f) % 13u;
            v = get_d(c, fields[other].off) * ((double)(int8_t)fz_u8(f) / 8.0);
            break;
        }
        }
        set_d(c, fields[sel].off, v);
    }
}

/* A short deterministic stream: drive-frequency carrier, beat, noise. */
static void synth(float *x, size_t n, double fs, double fd, uint64_t seed)
{
    size_t i;
    double w = FZ_TWO_PI * fd / fs;
    for (i = 0; i < n; i++) {
        double noise = (double)(fz_rng(&seed) >> 11) * 0x1p-53 - 0.5;
        x[i] = (float)(0.3 * sin(w * (double)i) + 0.1 * cos(w * (double)i + 0.2) + 0.01 * noise);
    }
}

static void get_az(const mmg *h, mmg_azimuth *a)
{
    int rc;
    memset(a, 0, sizeof(*a));
    a->struct_size = sizeof(*a);
    rc = mmg_get_azimuth(h, a);
    FZ_CHECK(rc == MMG_OK, "get_azimuth after a successful create returned %d", rc);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    mmg_config c, *pc = &c, *small = NULL;
    fz f = {data, size};
    unsigned mode = fz_u8(&f);
    char msg[300];
    size_t cap, k, fp;
    int rc, rc2;
    double mth;
    mmg *h = NULL;

    mmg_config_init(&c);
    if (mode & 1) {
        k = f.n < sizeof(c) ? f.n : sizeof(c);
        memcpy(&c, f.p, k);
        f.p += k;
        f.n -= k;
    } else {
        int edits = 0;
        while (f.n && edits++ < 64)
            edit(&c, &f);
    }
    if (mode & 2)
        c.struct_size = mode & 4 ? CFG_V0 : sizeof(c);
    if (c.struct_size == CFG_V0) {
        /* an old caller's struct really is that small */
        small = malloc(CFG_V0);
        if (!small)
            return 0;
        memcpy(small, &c, CFG_V0);
        pc = small;
    }

    /* check, with a message buffer of arbitrary capacity and canaries after it */
    cap = (size_t)(mode >> 3) * 9u; /* 0 .. 279 */
    memset(msg, 0x7e, sizeof(msg));
    rc = mmg_config_check(pc, cap ? msg : NULL, cap);
    FZ_CHECK(rc == MMG_OK || rc == MMG_E_STRUCT_SIZE || rc == MMG_E_CONFIG || rc == MMG_E_THRESHOLD,
             "config_check returned %d", rc);
    for (k = cap; k < sizeof(msg); k++)
        FZ_CHECK(msg[k] == 0x7e, "message written past cap %zu at %zu", cap, k);
    if (cap) {
        FZ_CHECK(memchr(msg, 0, cap) != NULL, "message not terminated within cap %zu", cap);
        FZ_CHECK((rc == MMG_OK) == (msg[0] == 0), "rc %d with message \"%s\"", rc, msg);
    }
    FZ_CHECK(mmg_config_check(pc, NULL, 123) == rc, "check with NULL msg disagrees");

    fp = mmg_footprint(pc);
    FZ_CHECK((fp != 0) == (rc == MMG_OK), "footprint %zu for check rc %d", fp, rc);
    rc2 = mmg_threshold(pc, &mth);
    FZ_CHECK(rc2 == MMG_OK || rc2 == MMG_E_STRUCT_SIZE || rc2 == MMG_E_RANGE, "threshold rc %d", rc2);
    FZ_CHECK(rc2 != MMG_OK || (!isnan(mth) && mth >= 0.0), "threshold %g", mth);
    FZ_CHECK(rc != MMG_E_STRUCT_SIZE || rc2 == MMG_E_STRUCT_SIZE, "threshold accepts a bad struct_size");

    rc2 = mmg_create(pc, &h);
    if (rc != MMG_OK) {
        FZ_CHECK(rc2 == rc && h == NULL, "create rc %d (check %d), handle %p", rc2, rc, (void *)h);
    } else {
        mmg_azimuth a0, a1, a2;
        unsigned char *mem;
        mmg *hm = NULL;
        float x[2048];
        FZ_CHECK(rc2 == MMG_OK && h != NULL, "create of a valid config returned %d", rc2);
        mem = aligned_alloc(MMG_ALIGNMENT, (fp + 2 * MMG_ALIGNMENT) & ~(size_t)(MMG_ALIGNMENT - 1));
        FZ_CHECK(mem != NULL, "out of memory for %zu bytes", fp);
        FZ_CHECK(mmg_create_in(mem, fp - 1, pc, &hm) == MMG_E_BUFFER && hm == NULL, "short buffer");
        FZ_CHECK(mmg_create_in(mem + 8, fp, pc, &hm) == MMG_E_ALIGN && hm == NULL, "misaligned");
        FZ_CHECK(mmg_create_in(mem, fp, pc, &hm) == MMG_OK && hm == (mmg *)mem, "create_in");
        get_az(h, &a0);
        get_az(hm, &a1);
        fz_check_azimuth(&a0, 0, 0);
        FZ_CHECK(memcmp(&a0, &a1, sizeof(a0)) == 0, "heap and caller-memory handles differ");
        synth(x, 2048, c.sample_rate_hz, c.drive_freq_hz, size);
        FZ_CHECK(mmg_feed_samples(h, x, 2048) == MMG_OK, "feed");
        FZ_CHECK(mmg_feed_samples(hm, x, 1000) == MMG_OK && mmg_feed_samples(hm, x + 1000, 1048) == MMG_OK,
                 "feed");
        get_az(h, &a0);
        get_az(hm, &a1);
        fz_check_azimuth(&a0, 2048, 0);
        FZ_CHECK(memcmp(&a0, &a1, sizeof(a0)) == 0, "chunked feed differs");
        /* the old azimuth layout is filled only up to its size */
        {
            /* exactly the old size: ASan sees a write past it */
            unsigned char *old = malloc(AZ_V0);
            size_t sz = AZ_V0;
            FZ_CHECK(old != NULL, "oom");
            memset(old, 0, AZ_V0);
            memcpy(old, &sz, sizeof(sz));
            FZ_CHECK(mmg_get_azimuth(h, (mmg_azimuth *)(void *)old) == MMG_OK, "get_azimuth (old layout)");
            FZ_CHECK(memcmp(old + sizeof(size_t), (unsigned char *)&a0 + sizeof(size_t),
                            AZ_V0 - sizeof(size_t)) == 0,
                     "old-layout prefix differs");
            free(old);
        }
        /* reset = fresh */
        FZ_CHECK(mmg_reset(h) == MMG_OK, "reset");
        get_az(h, &a0);
        FZ_CHECK(mmg_create_in(mem, fp, pc, &hm) == MMG_OK, "create_in again");
        get_az(hm, &a2);
        FZ_CHECK(memcmp(&a0, &a2, sizeof(a0)) == 0, "reset handle differs from a fresh one");
        mmg_destroy(hm); /* caller memory: does nothing */
        mmg_destroy(h);
        free(mem);
    }
    free(small);
    return 0;
}
