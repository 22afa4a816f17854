#include "sim/phasor.h"

int mmg_sim_phasor_init(mmg_sim_phasor *ph, double f_hz, double fs_hz, uint64_t n0)
{
    if (mmg_nco_increment(f_hz, fs_hz, &ph->inc) != 0)
        return -1;
    ph->n0 = n0;
    ph->step = mmg_cexpi(mmg_nco_angle(ph->inc));
    ph->z = mmg_c(1.0, 0.0);
    return 0;
}

double mmg_sim_phasor_angle(const mmg_sim_phasor *ph, uint64_t n)
{
    /* n − n0 mod 2^64 times inc mod 2^128: exact for n >= n0 */
    return mmg_nco_angle(mmg_nco_phase_at(ph->inc, n - ph->n0));
}

mmg_cplx mmg_sim_phasor_exact(const mmg_sim_phasor *ph, uint64_t n)
{
    return mmg_cexpi(mmg_sim_phasor_angle(ph, n));
}
