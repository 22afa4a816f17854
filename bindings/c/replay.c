/* mmg-bind-replay: the C reference for the bindings' bit-identity test.
 *
 *   mmg-bind-replay FILE [--chunk N] [--method model|center] [--at N:BETA]...
 *
 * FILE holds raw native-endian float32 sense samples. They are fed with
 * the default configuration in chunks of N samples (default 1000); before
 * sample N of an --at option the turntable position is set to BETA (rad).
 * Every field of the final mmg_azimuth is printed, one per line, in struct
 * order: integers in decimal (flags in hex), doubles as a C99 hex float
 * (%a) and their IEEE-754 bit pattern. The Python and Rust replays print
 * exactly the same lines.
 */
#include <inttypes.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmg/mmg.h"

#define MAX_AT 64

static void dbl(const char *name, double v)
{
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    printf("%s %a %016" PRIx64 "\n", name, v, bits);
}

static int fail(const char *what, int rc)
{
    fprintf(stderr, "mmg-bind-replay: %s: %s\n", what, mmg_strerror(rc));
    return 1;
}

int main(int argc, char **argv)
{
    const char *path = NULL;
    size_t chunk = 1000, n, pos = 0, at_n[MAX_AT];
    double at_beta[MAX_AT];
    int nat = 0, k = 0, rc, i;
    mmg_config cfg;
    mmg *h;
    mmg_azimuth az;
    float *buf;
    long len;
    FILE *f;

    mmg_config_init(&cfg);
    for (i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--chunk") && i + 1 < argc) {
            chunk = (size_t)strtoull(argv[++i], NULL, 10);
        } else if (!strcmp(argv[i], "--method") && i + 1 < argc) {
            i++;
            cfg.method = !strcmp(argv[i], "center") ? MMG_METHOD_CENTER : MMG_METHOD_MODEL;
        } else if (!strcmp(argv[i], "--at") && i + 1 < argc && nat < MAX_AT) {
            char *end;
            at_n[nat] = (size_t)strtoull(argv[++i], &end, 10);
            if (*end != ':') {
                fprintf(stderr, "mmg-bind-replay: --at wants N:BETA\n");
                return 2;
            }
            at_beta[nat++] = strtod(end + 1, NULL);
        } else if (!path && argv[i][0] != '-') {
            path = argv[i];
        } else {
            fprintf(stderr, "usage: mmg-bind-replay FILE [--chunk N] [--method model|center] [--at N:BETA]...\n");
            return 2;
        }
    }
    if (!path || chunk == 0)
        return fprintf(stderr, "mmg-bind-replay: need FILE and --chunk > 0\n"), 2;
    f = fopen(path, "rb");
    if (!f || fseek(f, 0, SEEK_END) != 0 || (len = ftell(f)) < 0 || fseek(f, 0, SEEK_SET) != 0) {
        perror(path);
        return 1;
    }
    n = (size_t)len / sizeof(float);
    buf = malloc(n ? n * sizeof(float) : 1);
    if (!buf || fread(buf, sizeof(float), n, f) != n) {
        perror(path);
        return 1;
    }
    fclose(f);

    rc = mmg_create(&cfg, &h);
    if (rc != MMG_OK)
        return fail("mmg_create", rc);
    while (pos < n || k < nat) {
        size_t stop = k < nat ? at_n[k] : n, m;
        if (stop > n)
            stop = n;
        while (pos < stop) {
            m = stop - pos < chunk ? stop - pos : chunk;
            rc = mmg_feed_samples(h, buf + pos, m);
            if (rc != MMG_OK)
                return fail("mmg_feed_samples", rc);
            pos += m;
        }
        if (k < nat) {
            rc = mmg_set_position(h, at_beta[k++]);
            if (rc != MMG_OK)
                return fail("mmg_set_position", rc);
        }
    }
    memset(&az, 0, sizeof az);
    az.struct_size = sizeof az;
    rc = mmg_get_azimuth(h, &az);
    if (rc != MMG_OK)
        return fail("mmg_get_azimuth", rc);
    printf("state %d\n", az.state);
    printf("flags 0x%x\n", az.flags);
    dbl("azimuth_rad", az.azimuth_rad);
    dbl("sigma_rad", az.sigma_rad);
    dbl("rate_rad_s", az.rate_rad_s);
    dbl("rate_sigma_rad_s", az.rate_sigma_rad_s);
    dbl("quadrature_rad_s", az.quadrature_rad_s);
    dbl("center", az.center);
    dbl("swing", az.swing);
    dbl("elapsed_s", az.elapsed_s);
    printf("samples %llu\n", az.samples);
    printf("rejected %llu\n", az.rejected);
    printf("positions %u\n", az.positions);
    dbl("azimuth_alt_rad", az.azimuth_alt_rad);
    dbl("quadrature_sigma_rad_s", az.quadrature_sigma_rad_s);
    dbl("feedthrough_re", az.feedthrough_re);
    dbl("feedthrough_im", az.feedthrough_im);
    dbl("bias_rad_s", az.bias_rad_s);
    dbl("bias_sigma_rad_s", az.bias_sigma_rad_s);
    dbl("mismatch_chi2", az.mismatch_chi2);
    dbl("settle_remaining_s", az.settle_remaining_s);
    printf("used %llu\n", az.used);
    mmg_destroy(h);
    free(buf);
    return 0;
}
