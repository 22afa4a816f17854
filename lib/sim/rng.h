/* The simulator's random numbers: a seedable generator whose output is the
 * same on every platform (docs/simulator.md, "Random numbers").
 *
 * Integers: xoshiro256++ (Blackman & Vigna 2019), its 256-bit state filled
 * from the 64-bit seed by SplitMix64 (Steele, Lea & Flood 2014), the
 * seeding its authors recommend. Gaussians: a 256-layer ziggurat (Marsaglia
 * & Tsang 2000) with the layer index taken from bits disjoint from the
 * abscissa (Doornik 2005). The tables are constants (rng_tables.h, made by
 * gen_ziggurat.py); the rare wedge and tail tests use the exp and log of
 * rng.c, built from IEEE +, −, ×, ÷ only, so with FLT_EVAL_METHOD == 0 and
 * no FMA contraction every platform produces the same bits. */
#ifndef MMG_SIM_RNG_H
#define MMG_SIM_RNG_H

#include <stdint.h>

typedef struct mmg_sim_rng {
    uint64_t s[4];
} mmg_sim_rng;

/* Seed stream `stream` (0, 1, ...) of `seed`: the state is SplitMix64
 * outputs 4·stream … 4·stream + 3 of the sequence started at `seed`. */
void mmg_sim_rng_seed(mmg_sim_rng *g, uint64_t seed, unsigned stream);

/* Next 64-bit output of xoshiro256++. */
static inline uint64_t mmg_sim_rng_u64(mmg_sim_rng *g)
{
    uint64_t *s = g->s;
    uint64_t x = s[0] + s[3];
    uint64_t r = ((x << 23) | (x >> 41)) + s[0];
    uint64_t t = s[1] << 17;
    s[2] ^= s[0];
    s[3] ^= s[1];
    s[1] ^= s[2];
    s[0] ^= s[3];
    s[2] ^= t;
    s[3] = (s[3] << 45) | (s[3] >> 19);
    return r;
}

/* Standard normal deviate (mean 0, variance 1). */
double mmg_sim_rng_normal(mmg_sim_rng *g);

/* The deterministic helpers, exposed for the tests. */
double mmg_sim_exp_neg(double t);          /* e^t for t in [−8, 0] */
double mmg_sim_log_u53(uint64_t m);        /* ln(m·2^-53) for m in [1, 2^53] */

#endif
