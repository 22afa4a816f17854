/* mmg-bench: clock, medians, profiles, the ELF .text size. */
#define _POSIX_C_SOURCE 199309L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bench.h"
#include "mmg/mmg.h"

/* Process CPU time: on a shared machine (the project's host runs other
 * builds and fuzzers at load averages of 10 on 2 cores) wall-clock time
 * mostly measures the neighbours; CPU time leaves out the preemptions
 * (not the cache and memory sharing). */
double mb_now(void)
{
    struct timespec t;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

double mb_median(double *v, int n)
{
    if (n <= 0)
        return 0.0;
    qsort(v, (size_t)n, sizeof(double), cmp_double);
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double mb_uniform(uint64_t *s)
{
    *s ^= *s << 13;
    *s ^= *s >> 7;
    *s ^= *s << 17;
    return (double)(*s >> 11) * 0x1p-53;
}

void mb_profile(int which, mmg_config *c)
{
    mmg_config_init(c);
    if (which == 1) { /* f_s / f_drive not an integer, N·f_d/f_s neither */
        c->sample_rate_hz = 96000.0;
        c->drive_freq_hz = 2100.7;
        c->sense_freq_hz = 2100.7;
        c->pump_freq_hz = 2.0 * 2100.7 + 0.5;
    }
}

/* little-endian ELF64 (the host): section headers, their name table */
static uint64_t rd(const unsigned char *p, int n)
{
    uint64_t v = 0;
    int i;
    for (i = n - 1; i >= 0; i--)
        v = (v << 8) | p[i];
    return v;
}

long mb_elf_text_size(const char *path)
{
    FILE *f = path ? fopen(path, "rb") : NULL;
    unsigned char eh[64], sh[64], *names = NULL;
    uint64_t shoff, shentsize, shnum, shstrndx, stroff, strsize, i;
    long result = -1;
    if (!f)
        return -1;
    if (fread(eh, 1, sizeof(eh), f) != sizeof(eh) || memcmp(eh, "\177ELF", 4) != 0 || eh[4] != 2 ||
        eh[5] != 1)
        goto done;
    shoff = rd(eh + 0x28, 8);
    shentsize = rd(eh + 0x3a, 2);
    shnum = rd(eh + 0x3c, 2);
    shstrndx = rd(eh + 0x3e, 2);
    if (shentsize != 64 || shstrndx >= shnum)
        goto done;
    if (fseek(f, (long)(shoff + shstrndx * 64u), SEEK_SET) != 0 || fread(sh, 1, 64, f) != 64)
        goto done;
    stroff = rd(sh + 0x18, 8);
    strsize = rd(sh + 0x20, 8);
    if (strsize == 0 || strsize > (1u << 20))
        goto done;
    names = malloc((size_t)strsize + 1u);
    if (!names || fseek(f, (long)stroff, SEEK_SET) != 0 || fread(names, 1, (size_t)strsize, f) != strsize)
        goto done;
    names[strsize] = 0;
    for (i = 0; i < shnum; i++) {
        uint64_t nm;
        if (fseek(f, (long)(shoff + i * 64u), SEEK_SET) != 0 || fread(sh, 1, 64, f) != 64)
            break;
        nm = rd(sh, 4);
        if (nm < strsize && strcmp((const char *)names + nm, ".text") == 0) {
            result = (long)rd(sh + 0x20, 8);
            break;
        }
    }
done:
    free(names);
    fclose(f);
    return result;
}
