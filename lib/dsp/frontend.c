#include "dsp/frontend.h"

#include <float.h>
#include <math.h>
#include <string.h>

#include "dsp/nco.h"

/* The AVX2 build of the full-block loop: x86-64 with gcc or clang (the
 * target attribute and the CPU check are the only non-ISO parts; the loop
 * itself is the same portable C). -DMMG_FE_NO_AVX2 turns it off. */
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__)) && !defined(MMG_FE_NO_AVX2)
#define FE_AVX2 1
#else
#define FE_AVX2 0
#endif

/* Unrolling the lane loop before vectorization lets gcc keep the 4 lanes
 * of each sum in one vector (two with SSE2) across the group loop. */
#if defined(__clang__) || (defined(__GNUC__) && __GNUC__ >= 8)
#define FE_PRAGMA(x) _Pragma(#x)
#define FE_UNROLL(k) FE_PRAGMA(GCC unroll k)
#else
#define FE_UNROLL(k)
#endif
#define FE_UNROLL_LANES FE_UNROLL(4)
/* Per instruction set, the loop shape gcc vectorizes best: SSE2 (two lanes
 * per register) from the plain lane loop, AVX2 (four) from the unrolled
 * one (redefined for the AVX2 build below). The arithmetic is the same. */
#define FE_LANE_PRAGMA
#define FE_UNROLL_G
/* accumulators in a local array copied out at the end, or in the caller's
 * (again whichever gcc vectorizes: LOCAL for f32, PARAM for f64 AVX2) */
#define FE_ACC_LOCAL double a[7][MMG_FE_LANES]
#define FE_ACC_LOCAL_OUT(CHK) memcpy(out, a, (CHK) ? sizeof(a) : 6 * sizeof(a[0]))
#define FE_ACC_PARAM double(*a)[MMG_FE_LANES] = out
#define FE_ACC_PARAM_OUT(CHK) (void)0

#if FE_AVX2
#include <cpuid.h>

/* AVX2 and the OS saving the ymm registers (cpuid leaves 1 and 7, xgetbv).
 * Not __builtin_cpu_supports: that links libgcc's 4.5 KB CPU model. */
static int fe_have_avx2(void)
{
    unsigned a, b, c, d, lo, hi;
    if (!__get_cpuid(1, &a, &b, &c, &d) || !(c & bit_OSXSAVE) || !(c & bit_AVX))
        return 0;
    __asm__ volatile("xgetbv" : "=a"(lo), "=d"(hi) : "c"(0));
    (void)hi;
    if ((lo & 6u) != 6u) /* xmm and ymm state enabled */
        return 0;
    return __get_cpuid_count(7, 0, &a, &b, &c, &d) && (b & bit_AVX2) != 0;
}
#else
static int fe_have_avx2(void) { return 0; }
#endif

#define PI 3.14159265358979323846
#define SAMPLE_MAX 1e30

static double choose2(double k) { return k >= 2.0 ? 0.5 * k * (k - 1.0) : 0.0; }

double mmg_cic3_tap(int n, int i)
{
    /* bounded compositions i = a+b+c, 0 <= a,b,c < n (inclusion–exclusion) */
    double di = (double)i, dn = (double)n;
    if (i < 0 || i > 3 * n - 3)
        return 0.0;
    return choose2(di + 2.0) - 3.0 * choose2(di - dn + 2.0) + 3.0 * choose2(di - 2.0 * dn + 2.0) -
           choose2(di - 3.0 * dn + 2.0);
}

size_t mmg_frontend_table_bytes(int n) { return 8u * (size_t)((n + 3) / 4) * sizeof(double); }

void mmg_frontend_reset(mmg_frontend *fe)
{
    fe->j = 0;
    fe->missing = 0;
    fe->taint = 0;
    memset(fe->acc, 0, sizeof(fe->acc));
    fe->pend1 = mmg_c(0.0, 0.0);
    fe->pend2 = mmg_c(0.0, 0.0);
    fe->block = 0;
    fe->blk_phase = mmg_u128_make(0, 0);
    fe->anchor = mmg_cexpi(-fe->phi_d);
}

void mmg_frontend_init(mmg_frontend *fe, int n, mmg_u128 inc, double phi_d, double *table)
{
    double norm = 2.0 / ((double)n * (double)n * (double)n);
    int s, j, len = 4 * ((n + 3) / 4);
    fe->n = n;
    fe->phi_d = phi_d;
    for (j = 0; j < len; j++) {
        double th = j < n ? mmg_nco_angle(mmg_nco_phase_at(inc, (uint64_t)j)) : 0.0;
        table[j] = j < n ? cos(th) : 0.0; /* past N: zero steps of the last group */
        table[len + j] = j < n ? -sin(th) : 0.0;
    }
    fe->pc = table;
    fe->ps = table + len;
    /* Block b feeds output b+s with weight h[sN + N − 1 − j]: a quadratic in
     * j on each segment. Fit it exactly from j = 0, 1, 2 (integer values, so
     * the halves below are exact). */
    for (s = 0; s < 3; s++) {
        double v0 = mmg_cic3_tap(n, s * n + n - 1);
        double v1 = n > 1 ? mmg_cic3_tap(n, s * n + n - 2) : v0;
        double v2 = n > 2 ? mmg_cic3_tap(n, s * n + n - 3) : v1;
        double c1 = 0.5 * (-3.0 * v0 + 4.0 * v1 - v2);
        double c2 = 0.5 * (v0 - 2.0 * v1 + v2);
        if (n == 1) {
            c1 = 0.0;
            c2 = 0.0;
        } else if (n == 2) {
            c2 = 0.0;
            c1 = v1 - v0;
        }
        fe->w[s][0] = v0 * norm;
        fe->w[s][1] = c1 * norm;
        fe->w[s][2] = c2 * norm;
    }
    fe->blk_inc = mmg_u128_mul(inc, (uint64_t)n);
    fe->vec = (unsigned char)fe_have_avx2();
    fe->anchor_step = mmg_cexpi(-mmg_nco_angle(fe->blk_inc));
    mmg_frontend_reset(fe);
}

/* ---- the per-sample path and the block end --------------------------------
 * One lane step (the per-sample path, the block-end padding and, lane by
 * lane, the full-block loop all do exactly this). */
#define FE_STEP(a, l, ur, ui)                                                           \
    do {                                                                                \
        (a)[0][l] += (ur);                                                              \
        (a)[1][l] += (ui);                                                              \
        (a)[2][l] += (a)[0][l];                                                         \
        (a)[3][l] += (a)[1][l];                                                         \
        (a)[4][l] += (a)[2][l];                                                         \
        (a)[5][l] += (a)[3][l];                                                         \
    } while (0)

/* Fold the lane integrators (padded to G steps) into y_b; advance to the
 * next block. Lane l holds A_l = Σu, B_l = Σr·u, C_l = Σr(r+1)/2·u with
 * j = J_l − 4r, J_l = 4G + l, so (re and im alike; integer factors exact)
 *   M0 = Σ A_l,  M1 = Σ (J_l·A_l − 4·B_l),
 *   M2 = Σ ((J_l²·A_l − (8J_l + 16)·B_l) + 32·C_l),
 * each lane sum taken as (l0 + l2) + (l1 + l3). Lane by lane first, so
 * that it vectorizes like the integrator loop. One body, built once for
 * the base instruction set and once for AVX2 (same bits). */
#if defined(__GNUC__) || defined(__clang__)
#define FE_INLINE static inline __attribute__((always_inline))
#else
#define FE_INLINE static inline
#endif

#define FE_FINISH_ARGS                                                                  \
    mmg_frontend *fe, const double a[6][MMG_FE_LANES], int *tainted, const double wl[3][3], \
        double g4

FE_INLINE mmg_cplx fe_finish_impl(FE_FINISH_ARGS)
{
    double t[6][MMG_FE_LANES], m[6];
    mmg_cplx P[3], y;
    int l, k, s;
    FE_UNROLL_LANES
    for (l = 0; l < MMG_FE_LANES; l++) {
        double j1 = g4 + (double)l, j2 = j1 * j1, jb = 8.0 * j1 + 16.0;
        t[0][l] = a[0][l];
        t[1][l] = a[1][l];
        t[2][l] = j1 * a[0][l] - 4.0 * a[2][l];
        t[3][l] = j1 * a[1][l] - 4.0 * a[3][l];
        t[4][l] = (j2 * a[0][l] - jb * a[2][l]) + 32.0 * a[4][l];
        t[5][l] = (j2 * a[1][l] - jb * a[3][l]) + 32.0 * a[5][l];
    }
    for (k = 0; k < 6; k++)
        m[k] = (t[k][0] + t[k][2]) + (t[k][1] + t[k][3]);
    for (s = 0; s < 3; s++) {
        const double *w = wl[s];
        double q[2];
        for (k = 0; k < 2; k++)
            q[k] = w[0] * m[k] + w[1] * m[2 + k] + w[2] * m[4 + k];
        P[s] = mmg_cmul(mmg_c(q[0], q[1]), fe->anchor);
    }
    y = mmg_cadd(fe->pend1, P[0]);
    fe->pend1 = mmg_cadd(fe->pend2, P[1]);
    fe->pend2 = P[2];
    if (fe->missing)
        fe->taint |= 7u;
    *tainted = (int)(fe->taint & 1u);
    fe->taint >>= 1;
    fe->missing = 0;
    fe->j = 0;
    fe->block++;
    fe->blk_phase = mmg_u128_add(fe->blk_phase, fe->blk_inc);
    if (fe->block % MMG_FE_REANCHOR == 0)
        fe->anchor = mmg_cexpi(-(mmg_nco_angle(fe->blk_phase) + fe->phi_d));
    else
        fe->anchor = mmg_cmul(fe->anchor, fe->anchor_step);
    return y;
}

#if defined(__GNUC__) || defined(__clang__)
#define FE_NOINLINE __attribute__((noinline))
#else
#define FE_NOINLINE
#endif

FE_NOINLINE static mmg_cplx fe_finish(FE_FINISH_ARGS)
{
    return fe_finish_impl(fe, a, tainted, wl, g4);
}

#if FE_AVX2
#define FE_AVX2_FN __attribute__((target("avx2")))
#endif

mmg_cplx mmg_frontend_block_end(mmg_frontend *fe, int *tainted)
{
    mmg_cplx y;
    int l;
    /* lanes without a sample in the last group take a zero step */
    for (l = (fe->n & 3) ? (fe->n & 3) : MMG_FE_LANES; l < MMG_FE_LANES; l++)
        FE_STEP(fe->acc, l, 0.0, 0.0);
    y = fe_finish(fe, (const double(*)[MMG_FE_LANES])fe->acc, tainted,
                  (const double(*)[3])fe->w, 4.0 * (double)((fe->n + 3) / 4));
    memset(fe->acc, 0, sizeof(fe->acc));
    return y;
}

/* ---- the full-block loop ---------------------------------------------------
 * The 4 lanes side by side (in vector registers), per lane the same
 * operations as FE_STEP, on a block whose samples are all finite and in
 * range (proved before or inside the loop, else the block takes the
 * per-sample path). The table is 16-byte aligned (mmg_create lays it out
 * so; checked at run time). */
#if defined(__GNUC__) || defined(__clang__)
#define FE_ALIGNED(p) ((const double *)__builtin_assume_aligned((p), 16))
#else
#define FE_ALIGNED(p) (p)
#endif

/* One group of 4 samples, lane l from XP[IDX(l)], table entries OFF + l. */
#define FE_GROUP(XP, IDX, OFF, T, CHK)                                                  \
    do {                                                                                \
        int l_;                                                                         \
        FE_LANE_PRAGMA                                                                  \
        for (l_ = 0; l_ < MMG_FE_LANES; l_++) {                                         \
            T xt_ = (XP)[IDX(l_)];                                                      \
            double xv_ = (double)xt_;                                                   \
            double ur_, ui_;                                                            \
            ur_ = xv_ * pc[(OFF) + l_];                                                 \
            ui_ = xv_ * ps[(OFF) + l_];                                                 \
            if (CHK)                                                                    \
                a[6][l_] += fabs(ur_) + fabs(ui_);                                      \
            a[0][l_] += ur_;                                                            \
            a[1][l_] += ui_;                                                            \
            a[2][l_] += a[0][l_];                                                       \
            a[3][l_] += a[1][l_];                                                       \
            a[4][l_] += a[2][l_];                                                       \
            a[5][l_] += a[3][l_];                                                       \
        }                                                                               \
    } while (0)

/* The first group of a block: the integrators start from +0, and
 * 0 + u = u exactly (u = −0 gives +0: the same as the zero step's rule). */
#define FE_GROUP0(XP, T, CHK)                                                           \
    do {                                                                                \
        int l_;                                                                         \
        FE_LANE_PRAGMA                                                                  \
        for (l_ = 0; l_ < MMG_FE_LANES; l_++) {                                         \
            double xv_ = (double)(XP)[l_];                                              \
            double ur_ = xv_ * pc[l_], ui_ = xv_ * ps[l_];                              \
            if (CHK)                                                                    \
                a[6][l_] = fabs(ur_) + fabs(ui_);                                       \
            a[0][l_] = 0.0 + ur_;                                                       \
            a[1][l_] = 0.0 + ui_;                                                       \
            a[2][l_] = 0.0 + a[0][l_];                                                  \
            a[3][l_] = 0.0 + a[1][l_];                                                  \
            a[4][l_] = 0.0 + a[2][l_];                                                  \
            a[5][l_] = 0.0 + a[3][l_];                                                  \
        }                                                                               \
    } while (0)

/* The last, partial group reads the block's last 4 samples (in bounds),
 * rotated so that lane l gets sample 4·full + l; the lanes past N read
 * earlier samples of the block (finite: they are checked too), which
 * meet table entries 0 and so give u = ±0, the same as a zero step (an
 * integrator that starts at +0 never becomes −0, so ±0 addends leave it
 * unchanged alike). */
#define FE_IDX0(l) (l)
#define FE_IDX1(l) (((l) + 3) & 3)
#define FE_IDX2(l) (((l) + 2) & 3)
#define FE_IDX3(l) (((l) + 1) & 3)

/* Σ|x| over the block in 4 lanes: a sum of non-negative terms rounds
 * monotonically, so a sum <= 1e30 proves every sample finite and in range
 * (NaN and Inf stick). A loop of its own: it vectorizes more reliably
 * than the same sum inside the integrator loop. */
#define FE_CHECK_BODY(T)                                                                \
    T sa[MMG_FE_LANES] = {0};                                                           \
    int g, l;                                                                           \
    for (g = 0; g < full; g++) {                                                        \
        FE_UNROLL_LANES                                                                 \
        for (l = 0; l < MMG_FE_LANES; l++)                                              \
            sa[l] += FE_ABS_##T(x[MMG_FE_LANES * g + l]);                               \
    }                                                                                   \
    for (l = MMG_FE_LANES * full; l < n; l++)                                           \
        sa[0] += FE_ABS_##T(x[l]);                                                      \
    return (double)((sa[0] + sa[1]) + (sa[2] + sa[3])) <= SAMPLE_MAX

#define FE_ABS_float(v) fabsf(v)
#define FE_ABS_double(v) fabs(v)

/* Whether any of n doubles is subnormal (nonzero, |x| < 2^-1022): on the
 * bits b = |x| (no floating-point operation touches a subnormal), the
 * sign bit of (b − 2^52) & ~(b − 1) is set exactly for 1 <= b < 2^52. The
 * fast loops take no subnormal input (see FE_FLUSH_BODY). */
#define FE_SUBNORMAL_BODY                                                               \
    uint64_t m[MMG_FE_LANES] = {0};                                                     \
    int g, l;                                                                           \
    for (g = 0; g < full; g++) {                                                        \
        FE_UNROLL_LANES                                                                 \
        for (l = 0; l < MMG_FE_LANES; l++) {                                            \
            uint64_t b_;                                                                \
            memcpy(&b_, &x[MMG_FE_LANES * g + l], sizeof(b_));                          \
            b_ &= 0x7fffffffffffffffu;                                                  \
            m[l] |= (b_ - 0x0010000000000000u) & ~(b_ - 1u);                            \
        }                                                                               \
    }                                                                                   \
    for (l = MMG_FE_LANES * full; l < n; l++) {                                         \
        uint64_t b_;                                                                    \
        memcpy(&b_, &x[l], sizeof(b_));                                                 \
        b_ &= 0x7fffffffffffffffu;                                                      \
        m[0] |= (b_ - 0x0010000000000000u) & ~(b_ - 1u);                                \
    }                                                                                   \
    return (((m[0] | m[1]) | (m[2] | m[3])) >> 63) != 0

static int fe_subnormal_f64(const double *x, int n, int full) { FE_SUBNORMAL_BODY; }
static int fe_check_range_f64(const double *x, int n, int full) { FE_CHECK_BODY(double); }

/* The integrator loop of one block into out[6][4] (a function of its own,
 * so that its vectorization does not depend on the code around it).
 * CHK: the range check inside the loop, on the products (a[6], summed by
 * the caller: the horizontal sum in here would keep gcc from vectorizing
 * the lane sums): for j < N,
 * |pc_j| + |ps_j| >= 1 − 2^-52 (a rounded unit phasor), so with the
 * rounding of the products and of the (monotone) sum of non-negative
 * terms, Σ(|ur| + |ui|) >= |x|·(1 − 2^-50) for every sample x; NaN and Inf
 * stick; the padded lanes add ±0. A sum <= 1e30·(1 − 2^-48) thus proves
 * every sample finite and in range. */
#define FE_INTEGRATE_BODY(T, CHK, ACC)                                                  \
    const double *pc = FE_ALIGNED(pc0), *ps = FE_ALIGNED(ps0);                          \
    FE_ACC_##ACC;                                                                       \
    const T *xw = x + n - MMG_FE_LANES;                                                 \
    const int full = n / MMG_FE_LANES, rem = n % MMG_FE_LANES;                          \
    int g;                                                                              \
    FE_GROUP0(x, T, CHK); /* n >= 4: sets the integrators */                            \
    FE_UNROLL_G                                                                         \
    for (g = 1; g < full; g++)                                                          \
        FE_GROUP(x + MMG_FE_LANES * g, FE_IDX0, MMG_FE_LANES * g, T, CHK);              \
    if (rem == 1)                                                                       \
        FE_GROUP(xw, FE_IDX1, MMG_FE_LANES * full, T, CHK);                             \
    else if (rem == 2)                                                                  \
        FE_GROUP(xw, FE_IDX2, MMG_FE_LANES * full, T, CHK);                             \
    else if (rem == 3)                                                                  \
        FE_GROUP(xw, FE_IDX3, MMG_FE_LANES * full, T, CHK);                             \
    FE_ACC_##ACC##_OUT(CHK)

/* The per-sample path (a block split across calls). A rejected sample
 * takes a zero step (the integrators still advance); a flushed one
 * (subnormal double) is mixed as 0.0, like the full-block loop does it.
 * Four good samples starting at lane 0 take one group step on fe->acc:
 * per lane the same operations as four single steps. */
#define FE_RUN_BODY(T, FLUSH)                                                           \
    size_t bad = 0, i = 0;                                                              \
    int j = fe->j;                                                                      \
    while (i < k) {                                                                     \
        double xv, ur = 0.0, ui = 0.0;                                                  \
        if ((j & (MMG_FE_LANES - 1)) == 0 && k - i >= MMG_FE_LANES &&                   \
            FE_GOOD(x[i]) & FE_GOOD(x[i + 1]) & FE_GOOD(x[i + 2]) & FE_GOOD(x[i + 3]) && \
            !(FLUSH && fe_subnormal_f64((const double *)(const void *)(x + i), 4, 1))) { \
            const double *pc = fe->pc + j, *ps = fe->ps + j;                            \
            double(*a)[MMG_FE_LANES] = fe->acc;                                         \
            FE_GROUP(x + i, FE_IDX0, 0, T, 0);                                          \
            i += MMG_FE_LANES;                                                          \
            j += MMG_FE_LANES;                                                          \
            continue;                                                                   \
        }                                                                               \
        xv = (double)x[i];                                                              \
        if (!(fabs(xv) <= SAMPLE_MAX)) {                                                \
            bad++;                                                                      \
        } else {                                                                        \
            if (FLUSH && !(fabs(xv) >= DBL_MIN))                                        \
                xv = 0.0;                                                               \
            ur = xv * fe->pc[j];                                                        \
            ui = xv * fe->ps[j];                                                        \
        }                                                                               \
        FE_STEP(fe->acc, j & (MMG_FE_LANES - 1), ur, ui);                               \
        i++;                                                                            \
        j++;                                                                            \
    }                                                                                   \
    fe->j = j;                                                                          \
    if (bad)                                                                            \
        fe->missing = 1;                                                                \
    return bad

#define FE_GOOD(v) (fabs((double)(v)) <= SAMPLE_MAX)

size_t mmg_frontend_run_f32(mmg_frontend *fe, const float *x, size_t k) { FE_RUN_BODY(float, 0); }

size_t mmg_frontend_run_f64(mmg_frontend *fe, const double *x, size_t k) { FE_RUN_BODY(double, 1); }

#define FE_CHECKED(a) ((a[6][0] + a[6][1]) + (a[6][2] + a[6][3]) <= SAMPLE_MAX * (1.0 - 0x1p-48))
#define FE_CHECKED_NO(a) 1

#define FE_INTEGRATE_ARGS(T)                                                            \
    const T *restrict x, int n, const double *restrict pc0, const double *restrict ps0, \
        double out[restrict 7][MMG_FE_LANES]

/* PREP gives the samples the fast loop may read: x itself, or NULL when
 * the block holds subnormal doubles; then FLUSHED tries the fast loop on a
 * copy with them set to +0 (the per-sample rule), else the block takes
 * the per-sample path. */
#define FE_BLOCKS_BODY(T, PREP, FLUSHED, CHECK, INTEGRATE, CHECKED, FINISH, RUN)        \
    const int n = fe->n;                                                                \
    const int fast = n >= MMG_FE_LANES && ((uintptr_t)fe->pc & 15u) == 0 &&             \
                     ((uintptr_t)fe->ps & 15u) == 0;                                    \
    const double g4 = 4.0 * (double)((n + 3) / 4);                                      \
    double wl[3][3];                                                                    \
    size_t bad = 0, b;                                                                  \
    memcpy(wl, fe->w, sizeof(wl));                                                      \
    for (b = 0; b < nb; b++, x += n) {                                                  \
        double a[7][MMG_FE_LANES];                                                      \
        const T *xs = fast && fe->j == 0 ? PREP(x, n) : NULL;                           \
        int done = 0;                                                                   \
        if (xs)                                                                         \
            done = CHECK(xs, n, n / MMG_FE_LANES) &&                                    \
                   (INTEGRATE(xs, n, fe->pc, fe->ps, a), CHECKED(a));                   \
        else if (fast && fe->j == 0)                                                    \
            done = FLUSHED(x, n, fe->pc, fe->ps, a) && CHECKED(a);                      \
        if (done) {                                                                     \
            y[b] = FINISH(fe, (const double(*)[MMG_FE_LANES])a, &tainted[b],            \
                          (const double(*)[3])wl, g4);                                  \
        } else {                                                                        \
            bad += RUN(fe, x, (size_t)(n - fe->j));                                     \
            y[b] = mmg_frontend_block_end(fe, &tainted[b]);                             \
        }                                                                               \
    }                                                                                   \
    return bad

static int fe_check_f32(const float *x, int n, int full) { FE_CHECK_BODY(float); }
#define fe_check_f64 fe_check_range_f64

/* A block with subnormal doubles: on x86, where an operation on a
 * subnormal costs ~100x, it is copied with them set to +0 (on the bits,
 * vectorizable) into a buffer of FE_FLUSH_MAX, so that it still takes the
 * fast loop (longer blocks go sample by sample). The buffer lives in a
 * function of its own: the stack of the normal path does not grow. On
 * other targets such blocks simply take the per-sample path. */
#if defined(__x86_64__) || defined(__i386__)
#define FE_FLUSH_MAX 256
#else
#define FE_FLUSH_MAX 0
#endif
#define FE_PREP_F32(x, n) (x)
#define FE_PREP_F64(x, n) (fe_subnormal_f64(x, n, n / MMG_FE_LANES) ? NULL : x)

/* out = x with the subnormals set to +0 */
#define FE_FLUSH_COPY_BODY                                                              \
    int i;                                                                              \
    for (i = 0; i < n; i++) {                                                           \
        uint64_t b_, a_, s_;                                                            \
        memcpy(&b_, &x[i], sizeof(b_));                                                 \
        a_ = b_ & 0x7fffffffffffffffu;                                                  \
        s_ = ((a_ - 0x0010000000000000u) & ~(a_ - 1u)) >> 63; /* 1: subnormal */        \
        b_ &= s_ - 1u;                                                                  \
        memcpy(&out[i], &b_, sizeof(b_));                                               \
    }

/* The block through the fast loop on a flushed copy: 1 if done (then a[]
 * holds its lane sums), 0 if it must take the per-sample path. */
#define FE_FLUSHED_BODY(INTEGRATE, CHECK)                                               \
    double xb[FE_FLUSH_MAX];                                                            \
    if (n > FE_FLUSH_MAX)                                                               \
        return 0;                                                                       \
    {                                                                                   \
        double *out = xb;                                                               \
        FE_FLUSH_COPY_BODY                                                              \
    }                                                                                   \
    if (!CHECK(xb, n, n / MMG_FE_LANES))                                                \
        return 0;                                                                       \
    INTEGRATE(xb, n, pc, ps, a);                                                        \
    return 1

#define FE_BLOCKS_ARGS(T) mmg_frontend *fe, const T *x, size_t nb, mmg_cplx *y, int *tainted

FE_NOINLINE static void fe_integrate_f32(FE_INTEGRATE_ARGS(float))
{
    FE_INTEGRATE_BODY(float, 0, LOCAL);
}

FE_NOINLINE static void fe_integrate_f64(FE_INTEGRATE_ARGS(double))
{
    FE_INTEGRATE_BODY(double, 0, LOCAL);
}

#define FE_FLUSHED_ARGS                                                                 \
    const double *x, int n, const double *pc, const double *ps, double a[7][MMG_FE_LANES]
#define FE_NO_FLUSHED(x, n, pc, ps, a) 0

#if FE_FLUSH_MAX > 0
FE_NOINLINE static int fe_flushed_f64(FE_FLUSHED_ARGS)
{
    FE_FLUSHED_BODY(fe_integrate_f64, fe_check_f64);
}
#else
#define fe_flushed_f64 FE_NO_FLUSHED
#endif

static size_t fe_blocks_f32(FE_BLOCKS_ARGS(float))
{
    FE_BLOCKS_BODY(float, FE_PREP_F32, FE_NO_FLUSHED, fe_check_f32, fe_integrate_f32,
                   FE_CHECKED_NO, fe_finish_impl, mmg_frontend_run_f32);
}

static size_t fe_blocks_f64(FE_BLOCKS_ARGS(double))
{
    FE_BLOCKS_BODY(double, FE_PREP_F64, fe_flushed_f64, fe_check_f64, fe_integrate_f64,
                   FE_CHECKED_NO, fe_finish, mmg_frontend_run_f64);
}

/* ---- the same loops built for AVX2 ----------------------------------------
 * (the base ones above are built for the target's baseline, SSE2 on
 * x86-64). In the AVX2 build the range check runs inside the loop. */
#if FE_AVX2
#undef FE_LANE_PRAGMA
#undef FE_UNROLL_G
#define FE_LANE_PRAGMA FE_UNROLL_LANES
#define FE_UNROLL_G FE_UNROLL(2)

#define FE_NO_CHECK(x, n, full) 1

FE_AVX2_FN static int fe_subnormal_f64_avx2(const double *x, int n, int full)
{
    FE_SUBNORMAL_BODY;
}
#define FE_PREP_F64_AVX2(x, n) (fe_subnormal_f64_avx2(x, n, n / MMG_FE_LANES) ? NULL : x)

FE_AVX2_FN FE_NOINLINE static void fe_integrate_f32_avx2(FE_INTEGRATE_ARGS(float))
{
    FE_INTEGRATE_BODY(float, 1, LOCAL);
}

FE_AVX2_FN FE_NOINLINE static void fe_integrate_f64_avx2(FE_INTEGRATE_ARGS(double))
{
    FE_INTEGRATE_BODY(double, 1, PARAM);
}

FE_AVX2_FN FE_NOINLINE static int fe_flushed_f64_avx2(FE_FLUSHED_ARGS)
{
    FE_FLUSHED_BODY(fe_integrate_f64_avx2, FE_NO_CHECK);
}

FE_AVX2_FN static size_t fe_blocks_f32_avx2(FE_BLOCKS_ARGS(float))
{
    FE_BLOCKS_BODY(float, FE_PREP_F32, FE_NO_FLUSHED, FE_NO_CHECK, fe_integrate_f32_avx2,
                   FE_CHECKED, fe_finish_impl, mmg_frontend_run_f32);
}

FE_AVX2_FN static size_t fe_blocks_f64_avx2(FE_BLOCKS_ARGS(double))
{
    FE_BLOCKS_BODY(double, FE_PREP_F64_AVX2, fe_flushed_f64_avx2, FE_NO_CHECK,
                   fe_integrate_f64_avx2, FE_CHECKED, fe_finish, mmg_frontend_run_f64);
}
#endif

size_t mmg_frontend_blocks_f32(FE_BLOCKS_ARGS(float))
{
#if FE_AVX2
    if (fe->vec)
        return fe_blocks_f32_avx2(fe, x, nb, y, tainted);
#endif
    return fe_blocks_f32(fe, x, nb, y, tainted);
}

size_t mmg_frontend_blocks_f64(FE_BLOCKS_ARGS(double))
{
#if FE_AVX2
    if (fe->vec)
        return fe_blocks_f64_avx2(fe, x, nb, y, tainted);
#endif
    return fe_blocks_f64(fe, x, nb, y, tainted);
}

mmg_cplx mmg_cic3_response(int n, double f, double fs)
{
    double w = 2.0 * PI * f / fs;
    mmg_cplx num, den, r;
    if (fabs(sin(0.5 * w)) < 1e-300)
        return mmg_c(1.0, 0.0); /* at a multiple of fs the boxcar sums n ones */
    /* Σ_{k<n} e^{−iwk} = e^{−iw(n−1)/2} sin(nw/2)/sin(w/2), avoids cancellation */
    num = mmg_cexpi(-0.5 * w * (double)(n - 1));
    r = mmg_cscale(num, sin(0.5 * w * (double)n) / ((double)n * sin(0.5 * w)));
    den = mmg_cmul(r, r);
    return mmg_cmul(den, r);
}
