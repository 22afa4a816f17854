/* White-box view of a handle (lib/core/internal.h): the create-time
 * ingredients that come out of libm (mixer phasor table: cos/sin; IIR
 * design: tan, sin; plant gains: Hill's method, exp/log/atan2/hypot via the
 * Floquet modes). Reported as "info" values, never failing, so the
 * host/target comparison can tell where a difference in the results
 * comes from. */
#include <string.h>

#include "core/internal.h"
#include "tp.h"

static uint64_t fnv(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = (const unsigned char *)p;
    size_t i;
    for (i = 0; i < n; i++) {
        h ^= b[i];
        h *= 0x100000001b3ull;
    }
    return h;
}

static _Alignas(MMG_ALIGNMENT) unsigned char mem[24576];

static void one(const mmg_config *c, const char *tag)
{
    mmg *h = NULL;
    uint64_t ht = 0xcbf29ce484222325ull, hi = ht;
    char name[64];
    size_t n = strlen(tag);
    int k;

    memcpy(name, tag, n);
    if (!tp_check(mmg_create_in(mem, sizeof(mem), c, &h) == MMG_OK, "inside: handle created"))
        return;
    for (k = 0; k < h->fe.n; k++) {
        ht = fnv(ht, &h->fe.pc[k], sizeof(double));
        ht = fnv(ht, &h->fe.ps[k], sizeof(double));
    }
    for (k = 0; k < h->chain.iir.sections; k++)
        hi = fnv(hi, &h->chain.iir.s[k], sizeof(h->chain.iir.s[k]));
#define NAME(s) (memcpy(name + n, s, sizeof(s)), name)
    tp_value_info_u64(NAME(".mixer_table_hash"), ht);
    tp_value_info_u64(NAME(".iir_coef_hash"), hi);
    tp_value(NAME(".iir.s0.a1"), h->chain.iir.s[0].a1, "info");
    tp_value(NAME(".noise_kappa"), h->chain.noise_kappa, "info");
    tp_value(NAME(".g_dc.re"), h->plant.g_dc.re, "info");
    tp_value(NAME(".g_dc.im"), h->plant.g_dc.im, "info");
    tp_value(NAME(".g_beat.re"), h->plant.g_beat.re, "info");
    tp_value(NAME(".g_beat.im"), h->plant.g_beat.im, "info");
    tp_value(NAME(".H_beat.re"), h->gains.H[1].re, "info");
    tp_value(NAME(".lambda0.re"), h->plant.lambda[0].re, "info");
#undef NAME
}

void t_inside(void)
{
    mmg_config c;
    mmg_config_init(&c);
    one(&c, "inside.default");
    tp_profile_b(&c);
    one(&c, "inside.profileB");
}
