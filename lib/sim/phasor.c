#include "sim/phasor.h"

#define TWO_PI 6.283185307179586476925286766559

double mmg_sim_angle(mmg_u128 ph)
{
    /* the phase as a signed 128-bit fraction of a cycle: hi·2^-64 + lo·2^-128 */
    double v;
    if (ph.hi >> 63) {
        mmg_u128 neg = mmg_u128_sub(mmg_u128_make(0, 0), ph);
        v = -((double)neg.hi * 0x1p-64 + (double)neg.lo * 0x1p-128);
    } else {
        v = (double)ph.hi * 0x1p-64 + (double)ph.lo * 0x1p-128;
    }
    return TWO_PI * v;
}


int mmg_sim_phasor_init(mmg_sim_phasor *ph, double f_hz, double fs_hz, uint64_t n0)
{
    if (mmg_nco_increment(f_hz, fs_hz, &ph->inc) != 0)
        return -1;
    ph->n0 = n0;
    ph->step = mmg_cexpi(mmg_sim_angle(ph->inc));
    ph->z = mmg_c(1.0, 0.0);
    return 0;
}

double mmg_sim_phasor_angle(const mmg_sim_phasor *ph, uint64_t n)
{
    /* n − n0 mod 2^64 times inc mod 2^128: exact for n >= n0 */
    return mmg_sim_angle(mmg_nco_phase_at(ph->inc, n - ph->n0));
}

mmg_cplx mmg_sim_phasor_exact(const mmg_sim_phasor *ph, uint64_t n)
{
    return mmg_cexpi(mmg_sim_phasor_angle(ph, n));
}
