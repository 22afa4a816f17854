/* The simulator object (include/mmg/sim.h) and the interfaces between its
 * parts: parameters (params.c), geometry and forcing (forcing.c), the exact
 * eq. (7)/(4) engine (lin.c), the eq. (3) Taylor engine (eq3.c), the
 * public functions (sim.c). */
#ifndef MMG_SIM_SIM_INTERNAL_H
#define MMG_SIM_SIM_INTERNAL_H

#include <stddef.h>
#include <stdint.h>

#include "mmg/sim.h"
#include "model/hill.h"
#include "sim/hillc.h"
#include "sim/phasor.h"
#include "sim/proptab.h"
#include "sim/rng.h"
#include "sim/tones.h"

#define MMG_SIM_MAGIC 0x4d53494du /* "MSIM" */

/* The layouts some release defined: sim.h as first pinned, and this one. */
#define MMG_SIM_PARAMS_SIZE_V0 (offsetof(mmg_sim_params, base_rate_dot) + 3 * sizeof(double))
#define MMG_SIM_TRUTH_SIZE_V0 (offsetof(mmg_sim_truth, alpha) + sizeof(double))

/* Powers of the pump phasor needed per sample (steady state, drive
 * transient, propagator table). */
#define MMG_SIM_PMAX (MMG_HILL_KMAX > MMG_SIM_TAB_J ? MMG_HILL_KMAX : MMG_SIM_TAB_J)

/* x(t_n) = Re(Z_n · Σ_{|k|<=K} C_k P_n^k), P_n = e^{iω_m t_n}, with Z_n a
 * carrier (e^{iΩ t_n}, or the decaying drive transient). The pairs ±k are
 * folded so one sample costs 4 multiplications per k:
 *   C_k P^k + C_{−k} conj(P^k) = (u c + v s) + i (x c + y s),  P^k = c + i s. */
typedef struct mmg_sim_poly {
    int K;
    mmg_cplx C[2 * MMG_HILL_KMAX + 1]; /* C[k + K] */
    mmg_cplx c0;
    double u[MMG_HILL_KMAX + 1], v[MMG_HILL_KMAX + 1];
    double x[MMG_HILL_KMAX + 1], y[MMG_HILL_KMAX + 1];
} mmg_sim_poly;

/* Time-constant quantities derived from the parameters. */
typedef struct mmg_sim_model {
    mmg_config dev;        /* device (full size) */
    mmg_sense sa;          /* α axis (sense), rad/s */
    mmg_sense sb;          /* β axis (eq. (3)) */
    double kappa;          /* forcing per rad/s: scale·|ω0² − Ω² + 2iaΩ| */
    double wd;             /* drive Ω, rad/s */
    double a_g;            /* drive damping a_γ = Ω/(2Q_γ) */
    double w_gd;           /* damped drive frequency √(Ω² − a_γ²) */
    double rate_y;         /* Φ̇y driving the Coriolis term (Earth + base + bias) */
    double earth[3];       /* Earth rate in body axes */
    double Fr, Fq;         /* eq. (7) forcing amplitudes, output units/s² */
    double force_gain;     /* √(two-sided force intensity) = density/√2 */
} mmg_sim_model;

/* Exact engine of eq. (7) and (4): α = α_ss + α_tr + α_h, see lin.c. */
typedef struct mmg_sim_lin {
    mmg_hill hill;          /* unit steady-state response (F̂ = 1) */
    mmg_sim_poly ss;        /* steady state α_ss (carrier E) */
    mmg_cplx bfe;           /* feedthrough b_f e^{iφ_d} */
    mmg_sim_tab tab;        /* per-sample propagator and noise of the α axis */
    double xh[2];           /* homogeneous part (α_h, α_h'/ω0) at sample n */
    int h_on;               /* homogeneous part propagated */
    double h_thr;           /* dropped once |x_h| <= h_thr (no force noise) */
    /* eq. (4): drive transient g_h = Re W(t), W ∝ e^{st} */
    int tr_on;
    mmg_cplx s;             /* −a_γ + iω_γd */
    mmg_sim_hill hb;        /* response B_k(s) to e^{st} */
    mmg_sim_poly tr;        /* α_tr = Re(W·Σ C_k P^k) */
    mmg_sim_phasor wph;     /* phase ω_γd (t − t_c) */
    uint64_t nc;            /* sample at which W = Wc */
    mmg_cplx Wc, W;         /* W(t_c), W(t_n) */
    mmg_cplx wstep;         /* e^{s h} */
    double tr_thr;          /* dropped once |W| <= tr_thr */
    /* the tones of the fast path (tones.h) */
    mmg_sim_bank ssb;       /* steady state α_ss */
    mmg_sim_bank fbb;       /* feedthrough */
    mmg_sim_ttab tt;        /* propagator harmonics */
    int ntr;                /* drive-transient tones (complex, damped) */
    mmg_cplx trT[2 * MMG_HILL_KMAX + 1], trR[2 * MMG_HILL_KMAX + 1], tramp[2 * MMG_HILL_KMAX + 1];
    int trk[2 * MMG_HILL_KMAX + 1];
} mmg_sim_lin;

#define MMG_SIM_E3_ORDER 40

/* Taylor engine of eq. (3), see eq3.c. Coordinates a = G_p α, b = G_p β
 * (output units), g = γ/γ0; y = (a, ȧ, b, ḃ, g, ġ). */
typedef struct mmg_sim_eq3 {
    double y[6];            /* state at sample n */
    double G, kg;           /* pickoff gain G_p, and κ_g = G_p γ0 */
    double gam0;            /* γ0 */
    double iA, iB, iC;      /* inertias */
    double base0[3];        /* base rate at sample n_set (Earth rate: md.earth) */
    double rdot[3];         /* its ramp, rad/s² */
    uint64_t n_set;
    int ramp;               /* rdot != 0 */
    /* equation coefficients as polynomials (degree <= 2) in u = t − t_n:
     * z̈_i = Σ_j (cv[i][j]·ż_j + cx[i][j]·z_j) + f[i] − ω_i² m_i sin θ · z_i + drive_i */
    double cv[3][3][3], cx[3][3][3], f[3][3];
    int ns;                 /* Taylor sub-steps per sample */
    int order;              /* Taylor order */
    double hs;              /* sub-step */
    mmg_cplx sub_d, sub_p;  /* e^{iΩ h_s}, e^{iω_m h_s} */
    mmg_cplx epd;           /* e^{iφ_d} */
    mmg_cplx emp;           /* e^{−iφ_p} */
    mmg_sim_tab tab_a, tab_b; /* noise of the α and β axes */
    double wpow[2][MMG_SIM_E3_ORDER + 1]; /* (ω h_s)^k / k!: drive (0), pump (1) */
} mmg_sim_eq3;

struct mmg_sim {
    uint32_t magic;
    mmg_sim_params p;        /* full-size copy */
    mmg_sim_model md;
    double fs, h;
    uint64_t n;              /* index of the next sample */
    mmg_sim_phasor ph_d, ph_p; /* drive e^{iΩ t_n}, pump e^{iω_m t_n} */
    mmg_sim_rng rng_pick, rng_force, rng_force_b;
    double last_alpha, last_drive, last_beta;
    mmg_sim_lin lin;
    mmg_sim_eq3 e3;
    struct mmg_sim *scratch; /* working copy for changes (allocated with the simulator) */
};

/* params.c */
int mmg__sim_params_import(const mmg_sim_params *user, mmg_sim_params *full);
int mmg__sim_params_check(const mmg_sim_params *p, mmg_config *dev);

/* forcing.c */
void mmg__sim_earth_body(double psi, double beta, double lat, double roll, double pitch,
                         double w[3]);
int mmg__sim_model_build(const mmg_sim_params *p, const mmg_config *dev, mmg_sim_model *md);
void mmg__sim_body_rate(const mmg_sim *s, uint64_t n, double w[3]);

/* poly (lin.c) */
void mmg__sim_poly_set(mmg_sim_poly *pl, const mmg_cplx *A, int K, mmg_cplx scale);
void mmg__sim_poly_state(const mmg_sim_poly *pl, mmg_cplx Z, mmg_cplx s, mmg_cplx P, double wm,
                         double *x, double *xdot);

/* lin.c: eq. (7)/(4) */
int mmg__sim_lin_setup(mmg_sim *s, int from_rest);
/* Apply a new model to t, a copy of s (which is read for the old state). */
int mmg__sim_lin_change(mmg_sim *t, const mmg_sim *s, const mmg_sim_model *nmd,
                        const mmg_sim_params *np);
void mmg__sim_lin_run(mmg_sim *s, double *out, size_t n);
void mmg__sim_lin_tones_seed(const mmg_sim *s, mmg_sim_lin *L, double a_g);
mmg_cplx mmg__sim_lin_drive_w(const mmg_sim *s, const mmg_sim_lin *L, double a_g);
double mmg__sim_lin_alpha_now(const mmg_sim *s);
double mmg__sim_lin_drive_now(const mmg_sim *s);

/* eq3.c */
int mmg__sim_eq3_setup(mmg_sim *s, int from_rest);
int mmg__sim_eq3_change(mmg_sim *s, const mmg_sim_model *nmd, const mmg_sim_params *np,
                        int restart_ramp);
void mmg__sim_eq3_run(mmg_sim *s, double *out, size_t n);

#endif
