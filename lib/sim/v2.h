/* Two doubles operated on lane by lane: GCC/Clang vector extensions (SSE2 on
 * x86-64, NEON on AArch64) where available, a struct otherwise. Every
 * operation is the IEEE operation of each lane, so both give the same bits. */
#ifndef MMG_SIM_V2_H
#define MMG_SIM_V2_H

#if (defined(__GNUC__) || defined(__clang__)) && !defined(MMG_SIM_SCALAR)
typedef double mmg_v2 __attribute__((vector_size(16)));
static inline mmg_v2 mmg_v2_set(double a, double b)
{
    mmg_v2 r = {a, b};
    return r;
}
static inline mmg_v2 mmg_v2_add(mmg_v2 a, mmg_v2 b) { return a + b; }
static inline mmg_v2 mmg_v2_sub(mmg_v2 a, mmg_v2 b) { return a - b; }
static inline mmg_v2 mmg_v2_mul(mmg_v2 a, mmg_v2 b) { return a * b; }
static inline double mmg_v2_lo(mmg_v2 a) { return a[0]; }
static inline double mmg_v2_hi(mmg_v2 a) { return a[1]; }
#else
typedef struct mmg_v2 {
    double v[2];
} mmg_v2;
static inline mmg_v2 mmg_v2_set(double a, double b)
{
    mmg_v2 r;
    r.v[0] = a;
    r.v[1] = b;
    return r;
}
static inline mmg_v2 mmg_v2_add(mmg_v2 a, mmg_v2 b) { return mmg_v2_set(a.v[0] + b.v[0], a.v[1] + b.v[1]); }
static inline mmg_v2 mmg_v2_sub(mmg_v2 a, mmg_v2 b) { return mmg_v2_set(a.v[0] - b.v[0], a.v[1] - b.v[1]); }
static inline mmg_v2 mmg_v2_mul(mmg_v2 a, mmg_v2 b) { return mmg_v2_set(a.v[0] * b.v[0], a.v[1] * b.v[1]); }
static inline double mmg_v2_lo(mmg_v2 a) { return a.v[0]; }
static inline double mmg_v2_hi(mmg_v2 a) { return a.v[1]; }
#endif

#endif
