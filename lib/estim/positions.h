/* Positions (turntable angles β with their attitude) and the azimuth fit
 * over them (DESIGN section 3):
 *   1 direction:  ψ = γ ± acos(R/(ω_N|e|)), ambiguous (the single-position
 *                 formula ψ = asin(−Φ̇y/ω_N) − β on a level base);
 *   2 directions: weighted LS for (ω_N cos ψ, ω_N sin ψ), ψ = atan2; if the
 *                 two are opposite (0°/180°), their half difference cancels
 *                 the bias and gives an ambiguous solution;
 *   ≥3 directions: weighted LS with the mechanical bias as third unknown,
 *                 needing neither latitude nor scale factor (level base).
 * Each position's sense-axis rate is R_k = ω_N (c_k cos ψ + s_k sin ψ)
 * + vert_k + b_m with (c_k, s_k, vert_k) from model/geometry.h. */
#ifndef MMG_ESTIM_POSITIONS_H
#define MMG_ESTIM_POSITIONS_H

#include <stdint.h>

#include "mmg/mmg.h"

typedef struct mmg_pos_rec {
    double beta, roll, pitch;
    double w, wr;    /* Σ 1/var, Σ rate/var */
    uint64_t used;   /* samples behind it */
} mmg_pos_rec;

typedef struct mmg_positions {
    int count;
    mmg_pos_rec rec[MMG_MAX_POSITIONS];
} mmg_positions;

typedef struct mmg_pos_fit {
    unsigned flags;      /* MMG_FLAG_AMBIGUOUS | OUT_OF_RANGE | BIAS_ESTIMATED | TILT */
    double psi, psi_alt; /* [0, 2π) */
    double sigma;
    double bias, bias_sigma;
    unsigned distinct;   /* distinct β with data */
} mmg_pos_fit;

void mmg_positions_clear(mmg_positions *p);

/* Index of the record for (beta, roll, pitch), or -1. */
int mmg_positions_find(const mmg_positions *p, double beta, double roll, double pitch);

/* Records the keys (b1, r1, p1) and, if have2, (b2, r2, p2) would need
 * beyond the existing ones: can they both be added within
 * MMG_MAX_POSITIONS? */
int mmg_positions_room_for(const mmg_positions *p, double b1, double r1, double p1, int have2,
                           double b2, double r2, double p2);

/* Merge one segment's rate estimate. Returns 0, or -1 when full. */
int mmg_positions_add(mmg_positions *p, double beta, double roll, double pitch, double rate,
                      double var, uint64_t used);

/* Fit ψ. Returns 0, or -1 when there is no data. */
int mmg_positions_fit(const mmg_positions *p, double latitude, mmg_pos_fit *out);

#endif
