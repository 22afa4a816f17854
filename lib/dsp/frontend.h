/* Mixer fused with a decimating third-order CIC (boxcar³) filter.
 *
 * For the current block of N samples (block-local index j) the front end
 * needs the moments M_k = Σ_j j^k·u_j, k = 0, 1, 2, of the mixed samples
 * u_j = x_j·p_j, p_j = e^{−i 2π frac(j·f_d/f_s)} from a table. At the end
 * of block b the block's contribution to the CIC3 outputs y_b, y_{b+1},
 * y_{b+2} is a fixed quadratic combination of the moments, rotated by the
 * exact block anchor e^{−i(2π frac(bN·f_d/f_s) + φ_d)}. The output
 *     y_b = Σ_i h_i · 2 x_{bN+N−1−i} e^{−iθ_{bN+N−1−i}},  h = boxcar_N³ / N³,
 * i.e. the demodulated stream 2 s e^{−iθ} through the CIC3, sampled at
 * t_b = (bN + N − 1)/f_s. Its response is exactly
 *     H_cic(f) = [(1 − e^{−iωN}) / (N (1 − e^{−iω}))]³,  ω = 2πf/f_s,
 * which has third-order nulls at every multiple of f_s/N: whatever aliases
 * into the passband on decimation is suppressed to (δf·N/f_s)³.
 *
 * How the moments are accumulated (two multiplications and six additions
 * per sample, no per-sample weights): the block is cut into G = ⌈N/4⌉
 * groups of 4 consecutive samples, lane l = j mod 4, group m = j div 4.
 * Each lane runs three cascaded integrators over its samples,
 *     A += u,  B += A,  C += B      (complex; re and im separately),
 * so that after the G steps of a block, with r = G − m,
 *     A_l = Σ u,  B_l = Σ r·u,  C_l = Σ r(r+1)/2·u.
 * A lane with no sample in the last (partial) group takes a step with
 * u = +0. Since j = J_l − 4r with J_l = 4G + l, the block end folds the 4
 * lanes into the moments exactly (integer coefficients; lane sums taken
 * in the fixed order (l0 + l2) + (l1 + l3)):
 *     M0 = Σ A_l,  M1 = Σ (J_l·A_l − 4·B_l),
 *     M2 = Σ ((J_l²·A_l − (8J_l + 16)·B_l) + 32·C_l).
 * Every lane sees the same operations in the same order whether its
 * samples come through the per-sample loop (any chunking) or through the
 * full-block loop, which runs the 4 lanes side by side and which gcc and
 * clang vectorize from plain C: the results are bit-identical
 * (tests/unit/test_frontend_fast.c).
 *
 * Input rules: non-finite samples and |x| > 1e30 are skipped (counted,
 * and the block is marked as missing). Subnormal doubles (|x| < 2^-1022,
 * possible only through the f64 entry) are taken as 0: their products
 * would be subnormal, which x86 cores compute ~100x slower, and no float
 * value is a subnormal double, so f32 and f64 input of the same values
 * still give the same bits. */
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
    unsigned char missing;          /* the current block lost a sample */
    unsigned char vec;              /* full-block loop: 0 portable C, 1 the same C built for AVX2 */
    unsigned taint;                 /* bit k: output b+k contains a lost sample */
    double acc[6][MMG_FE_LANES];    /* Are Aim Bre Bim Cre Cim per lane (per-sample path) */
    mmg_cplx pend1, pend2;          /* partial outputs b+1 and b+2 */
    mmg_cplx anchor, anchor_step;
    mmg_u128 blk_phase, blk_inc;    /* exact phase at the block start; N·inc */
    uint64_t block;                 /* index b of the current block */
    double phi_d;
    double w[3][3];                 /* CIC segment weights as polynomials in j, with 2/N³ */
    const double *pc, *ps;          /* cos and sin parts of p_j: 4⌈N/4⌉ entries each, 0 past N */
} mmg_frontend;

/* Bytes of table memory needed for decimation n (8⌈n/4⌉ doubles). */
size_t mmg_frontend_table_bytes(int n);

/* Fill the phasor table at `table` (16-byte aligned, mmg_frontend_table_bytes(n)
 * bytes) and initialise `fe`. inc is the drive NCO increment. */
void mmg_frontend_init(mmg_frontend *fe, int n, mmg_u128 inc, double phi_d, double *table);

/* Back to sample 0 (tables are kept). */
void mmg_frontend_reset(mmg_frontend *fe);

/* Finish the current (full) block: returns y_b and whether it is tainted.
 * Advances to block b+1. */
mmg_cplx mmg_frontend_block_end(mmg_frontend *fe, int *tainted);

/* Accumulate k samples starting at block-local index fe->j (j + k <= n),
 * one at a time (the scalar path). Rejected samples are returned as a
 * count; they mark the block as missing. */
size_t mmg_frontend_run_f32(mmg_frontend *fe, const float *x, size_t k);
size_t mmg_frontend_run_f64(mmg_frontend *fe, const double *x, size_t k);

/* nb whole blocks (start with fe->j == 0): the nb·n samples at x, each
 * block run and ended; y[b] and tainted[b] receive the outputs. Returns
 * the rejected count. Bit-identical to run + block_end per block; a block
 * goes through the vectorized loop when every sample is finite and
 * |x| <= 1e30, else through the scalar path. On x86-64 (gcc, clang) the
 * same C is also compiled for AVX2 and used when the CPU has it (fe->vec,
 * set by init; the same IEEE operations in the same order, no FMA
 * contraction: the same bits). */
size_t mmg_frontend_blocks_f32(mmg_frontend *fe, const float *x, size_t nb, mmg_cplx *y,
                               int *tainted);
size_t mmg_frontend_blocks_f64(mmg_frontend *fe, const double *x, size_t nb, mmg_cplx *y,
                               int *tainted);

/* The CIC3 response H_cic(f) at baseband frequency f, Hz. */
mmg_cplx mmg_cic3_response(int n, double f, double fs);

/* Integer CIC3 tap h_int[i] (Σ = n³), i in [0, 3n−3]; 0 elsewhere. */
double mmg_cic3_tap(int n, int i);

#endif
