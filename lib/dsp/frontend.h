/* Mixer fused with a decimating third-order CIC (boxcar³) filter.
 *
 * Per input sample x_n the front end accumulates, for the current block of
 * N samples (block-local index j), the moments M_k = Σ_j j^k·x_j·p_j with
 * p_j = e^{−i 2π frac(j·f_d/f_s)} from a table. At the end of block b the
 * block's contribution to the CIC3 outputs y_b, y_{b+1}, y_{b+2} is a fixed
 * quadratic combination of the moments, rotated by the exact block anchor
 * e^{−i(2π frac(bN·f_d/f_s) + φ_d)}. The output
 *     y_b = Σ_i h_i · 2 x_{bN+N−1−i} e^{−iθ_{bN+N−1−i}},  h = boxcar_N³ / N³,
 * i.e. the demodulated stream 2 s e^{−iθ} through the CIC3, sampled at
 * t_b = (bN + N − 1)/f_s. Its response is exactly
 *     H_cic(f) = [(1 − e^{−iωN}) / (N (1 − e^{−iω}))]³,  ω = 2πf/f_s,
 * which has third-order nulls at every multiple of f_s/N: whatever aliases
 * into the passband on decimation is suppressed to (δf·N/f_s)³.
 *
 * Sums are kept in 4 lanes by j mod 4 and folded in a fixed order at the
 * block end, so a vectorized full-block loop and the scalar per-sample loop
 * give bit-identical results, whatever the chunking of the input. */
#ifndef MMG_DSP_FRONTEND_H
#define MMG_DSP_FRONTEND_H

#include <stddef.h>
#include <stdint.h>

#include "common/cplx.h"
#include "dsp/u128.h"

#define MMG_FE_LANES 4
#define MMG_FE_REANCHOR 64 /* blocks between exact anchor recomputations */

typedef struct mmg_frontend {
    int n;                          /* decimation N */
    int j;                          /* samples already in the current block */
    int missing;                    /* the current block lost a sample */
    unsigned taint;                 /* bit k: output b+k contains a lost sample */
    double acc[6][MMG_FE_LANES];    /* M0re M0im M1re M1im M2re M2im per lane */
    mmg_cplx pend1, pend2;          /* partial outputs b+1 and b+2 */
    mmg_cplx anchor, anchor_step;
    mmg_u128 blk_phase, blk_inc;    /* exact phase at the block start; N·inc */
    uint64_t block;                 /* index b of the current block */
    double phi_d;
    double w[3][3];                 /* CIC segment weights as polynomials in j, with 2/N³ */
    const double *pc, *ps;          /* N entries each: cos and sin parts of p_j */
} mmg_frontend;

/* Bytes of table memory needed for decimation n (2n doubles). */
size_t mmg_frontend_table_bytes(int n);

/* Fill the phasor table (2n doubles at `table`) and initialise `fe`.
 * inc is the drive NCO increment. */
void mmg_frontend_init(mmg_frontend *fe, int n, mmg_u128 inc, double phi_d, double *table);

/* Back to sample 0 (tables are kept). */
void mmg_frontend_reset(mmg_frontend *fe);

/* Finish the current (full) block: returns y_b and whether it is tainted.
 * Advances to block b+1. */
mmg_cplx mmg_frontend_block_end(mmg_frontend *fe, int *tainted);

/* Accumulate k samples starting at block-local index fe->j (j + k <= n).
 * Non-finite samples and |x| > 1e30 are skipped and returned as a count;
 * they mark the block as missing. */
size_t mmg_frontend_run_f32(mmg_frontend *fe, const float *x, size_t k);
size_t mmg_frontend_run_f64(mmg_frontend *fe, const double *x, size_t k);

/* The CIC3 response H_cic(f) at baseband frequency f, Hz. */
mmg_cplx mmg_cic3_response(int n, double f, double fs);

/* Integer CIC3 tap h_int[i] (Σ = n³), i in [0, 3n−3]; 0 elsewhere. */
double mmg_cic3_tap(int n, int i);

#endif
