/* The whole decimating low-pass chain: CIC3 decimation by N, then a
 * Butterworth IIR at f_s/N. Chosen from the configuration at create time;
 * its complex gain at any baseband frequency is known exactly, so the
 * estimator divides it out at DC and ±Δ. */
#ifndef MMG_DSP_CHAIN_H
#define MMG_DSP_CHAIN_H

#include <stddef.h>

#include "common/cplx.h"
#include "dsp/biquad.h"

typedef struct mmg_chain {
    int n;              /* decimation */
    int order;          /* Butterworth order */
    double fs, fdec;    /* input and decimated sample rates, Hz */
    double fc;          /* IIR cutoff, Hz */
    mmg_iir iir;
    double iir_rate;    /* slowest IIR pole decay rate, 1/s */
    double noise_kappa; /* S_y(0)/σ_y²: output noise PSD at DC over its variance (white input) */
    double t_filter;    /* CIC span + IIR decay to 1e-7, s */
} mmg_chain;

/* Pick and design the chain. cutoff/order/decimation are the config's
 * requests (0 = automatic). Returns 0, or -1 with a reason in msg. */
int mmg_chain_design(double fs, double f_drive, double delta_hz, double cutoff, int order,
                     int decimation, mmg_chain *out, char *msg, size_t cap);

/* The same checks without computing noise_kappa (the impulse-response
 * sums: the costly part), for callers that only validate. */
int mmg_chain_check(double fs, double f_drive, double delta_hz, double cutoff, int order,
                    int decimation, char *msg, size_t cap);

/* Exact complex gain of the chain at baseband frequency f, Hz. */
mmg_cplx mmg_chain_response(const mmg_chain *c, double f);

#endif
