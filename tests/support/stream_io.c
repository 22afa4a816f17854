#include "stream_io.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define MAGIC "MMGTST02"

int stream_write(const char *path, const stream_info *info, const double *x)
{
    FILE *f = fopen(path, "wb");
    int ok;
    if (!f)
        return -1;
    ok = fwrite(MAGIC, 1, 8, f) == 8 && fwrite(info, sizeof(*info), 1, f) == 1;
    if (info->f32) {
        uint64_t i;
        for (i = 0; ok && i < info->n; i++) {
            float v = (float)x[i];
            ok = fwrite(&v, sizeof(v), 1, f) == 1;
        }
    } else {
        ok = ok && fwrite(x, sizeof(double), (size_t)info->n, f) == (size_t)info->n;
    }
    return fclose(f) == 0 && ok ? 0 : -1;
}

int stream_read(const char *path, stream_info *info, stream_data *d)
{
    FILE *f = fopen(path, "rb");
    char m[8];
    int ok = 0;
    d->f64 = NULL;
    d->f32 = NULL;
    if (!f)
        return -1;
    if (fread(m, 1, 8, f) == 8 && memcmp(m, MAGIC, 8) == 0 && fread(info, sizeof(*info), 1, f) == 1) {
        size_t n = (size_t)info->n;
        if (info->f32) {
            d->f32 = malloc(n * sizeof(float));
            ok = d->f32 && fread(d->f32, sizeof(float), n, f) == n;
        } else {
            d->f64 = malloc(n * sizeof(double));
            ok = d->f64 && fread(d->f64, sizeof(double), n, f) == n;
        }
    }
    fclose(f);
    if (!ok) {
        stream_free(d);
        return -1;
    }
    return 0;
}

void stream_free(stream_data *d)
{
    free(d->f64);
    free(d->f32);
    d->f64 = NULL;
    d->f32 = NULL;
}

const char *stream_path(int argc, char **argv, const char *name)
{
    char want[80];
    size_t lw;
    int i;
    snprintf(want, sizeof(want), "/%s.stream", name);
    lw = strlen(want);
    for (i = 1; i < argc; i++) {
        size_t l = strlen(argv[i]);
        if (l >= lw && strcmp(argv[i] + l - lw, want) == 0)
            return argv[i];
    }
    return NULL;
}
