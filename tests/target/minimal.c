/* Minimal firmware for the size budget: the default profile created in a
 * static buffer, float samples fed, one azimuth read. Built twice: as is,
 * and with -DMINIMAL_BASELINE (same startup and C library, no libmmg), so
 * that the difference is what libmmg adds to an image. */
#include "mmg/mmg.h"

#ifndef MINIMAL_BASELINE
static _Alignas(MMG_ALIGNMENT) unsigned char mem[4096];
static float samples[500];
#endif

int main(void)
{
#ifndef MINIMAL_BASELINE
    mmg_config c;
    mmg *h;
    mmg_azimuth a;
    mmg_config_init(&c);
    if (mmg_create_in(mem, sizeof(mem), &c, &h) != MMG_OK)
        return 1;
    if (mmg_feed_samples(h, samples, sizeof(samples) / sizeof(samples[0])) != MMG_OK)
        return 2;
    a.struct_size = sizeof(a);
    if (mmg_get_azimuth(h, &a) != MMG_OK)
        return 3;
    return a.samples == 500 ? 0 : 4;
#else
    return 0;
#endif
}
