/* mmg-bench: liquid-dsp 1.5's equivalent chain (issue 7's table): nco_crcf
 * mixer, iirfilt_crcf 4th-order Butterworth low-pass (second-order
 * sections) on I and Q at the full rate, decimation by 100. Built only when
 * meson finds libliquid (MMG_BENCH_HAVE_LIQUID); never a dependency of the
 * libraries. */
#include "bench.h"

#ifdef MMG_BENCH_HAVE_LIQUID
#include <complex.h>
#include <liquid/liquid.h>

int mb_liquid_available(void) { return 1; }

double mb_liquid_run(const float *x, size_t k, double fs, double fd, double fc)
{
    nco_crcf nco = nco_crcf_create(LIQUID_NCO);
    iirfilt_crcf f = iirfilt_crcf_create_prototype(LIQUID_IIRDES_BUTTER, LIQUID_IIRDES_LOWPASS,
                                                   LIQUID_IIRDES_SOS, 4, (float)(fc / fs), 0.0f,
                                                   1.0f, 60.0f);
    float complex acc = 0.0f;
    double t0, t1;
    size_t i;
    int cnt = 0;
    nco_crcf_set_frequency(nco, (float)(2.0 * 3.14159265358979323846 * fd / fs));
    t0 = mb_now();
    for (i = 0; i < k; i++) {
        float complex v, y;
        nco_crcf_mix_down(nco, (float complex)x[i], &v);
        nco_crcf_step(nco);
        iirfilt_crcf_execute(f, v, &y);
        if (++cnt == 100) {
            cnt = 0;
            acc += y;
        }
    }
    t1 = mb_now();
    nco_crcf_destroy(nco);
    iirfilt_crcf_destroy(f);
    return crealf(acc) == 12345.678f ? -2.0 : t1 - t0; /* keeps acc observable */
}
#else
int mb_liquid_available(void) { return 0; }

double mb_liquid_run(const float *x, size_t k, double fs, double fd, double fc)
{
    (void)x;
    (void)k;
    (void)fs;
    (void)fd;
    (void)fc;
    return -1.0;
}
#endif
