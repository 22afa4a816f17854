/* The streaming path: feeding samples, decimated outputs into the
 * estimator, positions and attitude. */
#include <math.h>
#include <string.h>

#include "core/internal.h"
#include "dsp/nco.h"

#define BEAT_REANCHOR 64 /* outputs between exact beat-phasor recomputations */

static void ring_push(mmg *h, mmg_cplx z, uint64_t b)
{
    mmg_output *o;
    uint32_t idx;
    if (!h->ring_cap)
        return;
    idx = (h->ring_head + h->ring_count) % h->ring_cap;
    if (h->ring_count == h->ring_cap) {
        h->ring_head = (h->ring_head + 1) % h->ring_cap;
        h->ring_dropped++;
    } else {
        h->ring_count++;
    }
    o = &h->ring[idx];
    {
        mmg_cplx zc = mmg_cdiv(z, h->gains.H[0]);
        o->t_s = (double)(b * (uint64_t)h->chain.n + (uint64_t)h->chain.n - 1u) /
                 h->cfg.sample_rate_hz;
        o->z_re = zc.re;
        o->z_im = zc.im;
        o->beta_rad = h->beta;
    }
}

/* After a run of zeros the IIR state decays through the subnormal range,
 * where x86 cores take ~100x longer per operation (and |z|² underflows
 * well before). Every BEAT_REANCHOR outputs, state components below
 * 2^-400 (~4e-121) are set to 0: that far below any signal they change
 * nothing that double precision can represent next to it, and the chain
 * stays out of subnormal arithmetic (deterministic: chunk-invariant). */
static void iir_flush_tiny(mmg *h)
{
    const double tiny = 0x1p-400;
    int k, c;
    for (k = 0; k < h->chain.iir.sections; k++)
        for (c = 0; c < 2; c++) {
            if (fabs(h->iir.w1[k][c]) < tiny)
                h->iir.w1[k][c] = 0.0;
            if (fabs(h->iir.w2[k][c]) < tiny)
                h->iir.w2[k][c] = 0.0;
        }
}

/* One CIC3 output y_b: bridge lost samples, low-pass, regression.
 * Inlined into the two feed loops (its only callers). */
#if defined(__GNUC__) || defined(__clang__)
__attribute__((always_inline))
#endif
static inline void emit_output(mmg *h, mmg_cplx y, int tainted)
{
    uint64_t b = h->out_index;
    mmg_cplx z, e = h->ephasor;

    if (tainted) {
        /* the output's window lost samples: a smooth stand-in keeps the IIR
         * near the signal (linear extrapolation, then hold), and the
         * estimator skips it */
        if ((uint64_t)h->gap < h->short_gap)
            y = mmg_csub(mmg_cscale(h->yhist[0], 2.0), h->yhist[1]);
        else
            y = h->yhist[0];
        h->gap++;
    } else {
        if ((uint64_t)h->gap > h->short_gap)
            h->blank_until = b + h->blank_len; /* the IIR still remembers the stand-ins */
        h->gap = 0;
    }
    h->yhist[1] = h->yhist[0];
    h->yhist[0] = y;
    z = mmg_iir_step(&h->chain.iir, &h->iir, y);
    if (h->ring_cap)
        ring_push(h, z, b);

    if (b >= h->seg_first) {
        if (!h->seg_started) {
            mmg_lsq_start(&h->lsq, h->cfg.method, h->plant.ntr, h->gstep);
            h->seg_started = 1;
        }
        if (!tainted && b >= h->blank_until)
            mmg_lsq_add(&h->lsq, z, e);
        mmg_lsq_tick(&h->lsq);
    }

    h->out_index++;
    h->beat_phase = mmg_u128_add(h->beat_phase, h->beat_step);
    if (h->out_index % BEAT_REANCHOR == 0) {
        h->ephasor = mmg_cexpi(mmg_nco_angle(h->beat_phase));
        iir_flush_tiny(h);
    } else {
        h->ephasor = mmg_cmul(h->ephasor, h->estep);
    }
}

/* Whole blocks go through the front end's vectorized block loop, up to
 * FEED_BATCH at a time; a block split across calls goes sample by sample
 * (bit-identical either way). The batch's outputs sit on the stack: small
 * on the embedded targets, whose feed path must stay shallow. */
#if defined(__x86_64__) || defined(__aarch64__)
#define FEED_BATCH 16
#else
#define FEED_BATCH 4
#endif

#define FEED_BODY(RUN, BLOCKS)                                                          \
    const int nblk = h->fe.n;                                                           \
    if (!s && n)                                                                        \
        return MMG_E_NULL;                                                              \
    h->samples += n;                                                                    \
    while (n) {                                                                         \
        size_t k = (size_t)(nblk - h->fe.j), nb = 0, i;                                 \
        mmg_cplx yb[FEED_BATCH];                                                        \
        int tb[FEED_BATCH];                                                             \
        if (k == (size_t)nblk && n >= k) {                                              \
            nb = n / k;                                                                 \
            if (nb > FEED_BATCH)                                                        \
                nb = FEED_BATCH;                                                        \
            h->rejected += BLOCKS(&h->fe, s, nb, yb, tb);                               \
            s += nb * k;                                                                \
            n -= nb * k;                                                                \
        } else {                                                                        \
            if (k > n)                                                                  \
                k = n;                                                                  \
            h->rejected += RUN(&h->fe, s, k);                                           \
            s += k;                                                                     \
            n -= k;                                                                     \
            if (h->fe.j == nblk) {                                                      \
                yb[0] = mmg_frontend_block_end(&h->fe, &tb[0]);                         \
                nb = 1;                                                                 \
            }                                                                           \
        }                                                                               \
        for (i = 0; i < nb; i++)                                                        \
            emit_output(h, yb[i], tb[i]);                                               \
    }                                                                                   \
    return MMG_OK

MMG_API int mmg_feed_samples(mmg *h, const float *s, size_t n)
{
    if (!h)
        return MMG_E_NULL;
    {
        FEED_BODY(mmg_frontend_run_f32, mmg_frontend_blocks_f32);
    }
}

MMG_API int mmg_feed_samples_f64(mmg *h, const double *s, size_t n)
{
    if (!h)
        return MMG_E_NULL;
    {
        FEED_BODY(mmg_frontend_run_f64, mmg_frontend_blocks_f64);
    }
}

/* Fold the current segment's estimate into its position record. */
static void finish_segment(mmg *h)
{
    mmg_seg_est est;
    if (h->seg_started && mmg_segment_estimate(&h->lsq, &h->gains, h->chain.noise_kappa, &est) == 0)
        mmg_positions_add(&h->pos, h->beta, h->roll, h->pitch, est.rate, est.rate_var, est.n);
    h->seg_started = 0;
    memset(&h->lsq, 0, sizeof(h->lsq));
}

MMG_API int mmg_set_position(mmg *h, double body_angle_rad)
{
    if (!h)
        return MMG_E_NULL;
    if (!isfinite(body_angle_rad) || fabs(body_angle_rad) > 1e3)
        return MMG_E_RANGE;
    /* the segment now ending and the new position must both find a record */
    if (!mmg_positions_room_for(&h->pos, body_angle_rad, h->roll, h->pitch, h->seg_started, h->beta,
                                h->roll, h->pitch))
        return MMG_E_POSITIONS;
    finish_segment(h);
    h->beta = body_angle_rad;
    /* +1: the block in progress straddles the start of the move; and a move
     * right after start must not cut the start-up settling short */
    h->seg_first = h->out_index + 1 + h->settle_position;
    if (h->seg_first < h->settle_start)
        h->seg_first = h->settle_start;
    return MMG_OK;
}

MMG_API int mmg_set_attitude(mmg *h, double roll_rad, double pitch_rad)
{
    const double lim = 0.5 * 3.14159265358979323846;
    if (!h)
        return MMG_E_NULL;
    if (!isfinite(roll_rad) || !isfinite(pitch_rad) || !(fabs(roll_rad) < lim) ||
        !(fabs(pitch_rad) < lim))
        return MMG_E_RANGE;
    /* the current segment's data take this attitude: keep room for its record */
    if (!mmg_positions_room_for(&h->pos, h->beta, roll_rad, pitch_rad, 0, 0.0, 0.0, 0.0))
        return MMG_E_POSITIONS;
    h->roll = roll_rad;
    h->pitch = pitch_rad;
    return MMG_OK;
}

MMG_API int mmg_read_output(mmg *h, mmg_output *buf, size_t cap, size_t *n)
{
    size_t k = 0;
    if (!h || !n || (!buf && cap))
        return MMG_E_NULL;
    while (k < cap && h->ring_count) {
        buf[k++] = h->ring[h->ring_head];
        h->ring_head = (h->ring_head + 1) % h->ring_cap;
        h->ring_count--;
    }
    *n = k;
    return MMG_OK;
}

MMG_API unsigned long long mmg_output_dropped(const mmg *h) { return h ? h->ring_dropped : 0; }
