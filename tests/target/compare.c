/* Host/target agreement: compare the "V name hex tol" lines of two logs.
 * tol "int" and "exact": identical bits; a number: relative difference
 * |a − b| / max(|a|, |b|) at most tol; "info" (a double) and "infoint"
 * (a hash): reported, never fail. When the two logs disagree on a
 * value's tolerance, the weaker one applies.
 * Every V name of the first log must be in the second. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAXV 256

typedef struct val {
    char name[64];
    uint64_t bits;
    char tol[16];
} val;

int tp_compare(const char *fa, const char *fb);

static int load(const char *path, val *v, int cap)
{
    FILE *f = fopen(path, "r");
    char line[512];
    int n = 0;
    if (!f) {
        fprintf(stderr, "compare: cannot open %s\n", path);
        return -1;
    }
    while (fgets(line, sizeof(line), f) && n < cap) {
        char name[64], hex[32], tol[16];
        if (line[0] != 'V' || line[1] != ' ')
            continue;
        if (sscanf(line + 2, "%63s %31s %15s", name, hex, tol) != 3)
            continue;
        strcpy(v[n].name, name);
        strcpy(v[n].tol, tol);
        v[n].bits = strtoull(hex, NULL, 16);
        n++;
    }
    fclose(f);
    return n;
}

static double as_double(uint64_t b)
{
    double d;
    memcpy(&d, &b, sizeof(d));
    return d;
}

/* distance in units in the last place (same sign, finite) */
static uint64_t ulps(uint64_t a, uint64_t b) { return a > b ? a - b : b - a; }

int tp_compare(const char *fa, const char *fb)
{
    static val A[MAXV], B[MAXV];
    int na = load(fa, A, MAXV), nb = load(fb, B, MAXV), i, j, fail = 0, checked = 0;
    double worst = 0.0;
    if (na < 0 || nb < 0)
        return 2;
    if (na == 0) {
        fprintf(stderr, "compare: no values in %s\n", fa);
        return 2;
    }
    for (i = 0; i < na; i++) {
        val *x = &A[i];
        const val *y = NULL;
        int bad = 0, isint = strcmp(x->tol, "int") == 0;
        double rel = 0.0;
        for (j = 0; j < nb; j++)
            if (strcmp(B[j].name, x->name) == 0)
                y = &B[j];
        if (!y) {
            printf("FAIL %-34s missing in %s\n", x->name, fb);
            fail++;
            continue;
        }
        checked++;
        /* the weaker of the two sides' tolerances: a target may declare a
         * value informational (TP_SOFT_DOUBLE in tp.h) */
        if (strcmp(y->tol, "infoint") == 0 || strcmp(y->tol, "info") == 0) {
            strcpy(x->tol, strcmp(y->tol, "infoint") == 0 || isint ? "infoint" : "info");
            isint = 0;
        }
        if (isint || strcmp(x->tol, "exact") == 0 || strcmp(x->tol, "infoint") == 0) {
            int info = strcmp(x->tol, "infoint") == 0;
            bad = x->bits != y->bits;
            printf("%s %-34s %s\n", info ? "info" : (bad ? "FAIL" : "ok  "), x->name,
                   bad ? "differs" : "identical");
            if (info)
                bad = 0;
        } else {
            double a = as_double(x->bits), b = as_double(y->bits);
            double m = fmax(fabs(a), fabs(b));
            rel = (a == b) ? 0.0 : fabs(a - b) / m;
            if (!(rel == rel))
                rel = (isnan(a) && isnan(b)) ? 0.0 : HUGE_VAL;
            if (strcmp(x->tol, "info") != 0) {
                bad = !(rel <= atof(x->tol));
                if (rel > worst)
                    worst = rel;
            }
            printf("%s %-34s rel %.3e  (%llu ulp)  %.17g vs %.17g\n",
                   bad ? "FAIL" : (strcmp(x->tol, "info") == 0 ? "info" : "ok  "), x->name, rel,
                   (unsigned long long)ulps(x->bits, y->bits), a, b);
        }
        fail += bad;
    }
    printf("compare: %d values, %d failed, worst relative difference %.3e\n", checked, fail,
           worst);
    return fail ? 1 : 0;
}
