/* Synthetic test streams written at build time (tests/gen_stream.c) and
 * read by the end-to-end tests, so the expensive independent generator
 * never runs under valgrind or the sanitizers. Same-machine binary files. */
#ifndef TESTS_STREAM_IO_H
#define TESTS_STREAM_IO_H

#include <stdint.h>

#include "synth.h"

#define STREAM_MAX_EVENTS 16

typedef struct stream_event {
    uint64_t at;                /* sample index at which the body moves */
    double beta, roll, pitch;
    int attitude;               /* 1: the event sets roll/pitch (and the test tells the library) */
    int kind;                   /* 0: position/attitude; 1: rate-table rate and pump state */
    double rate;                /* kind 1: sense-axis rate, rad/s */
    int pump_on;                /* kind 1: pump at the device depth (1) or off (0) */
} stream_event;

typedef struct stream_info {
    char name[48];
    synth_params p;             /* truth at the start */
    uint64_t n;                 /* samples */
    int nev;
    stream_event ev[STREAM_MAX_EVENTS];
    double crlb_model;          /* CRLB of ψ, feedthrough unknown (4 parameters), first position */
    double crlb_known;          /* CRLB of ψ, feedthrough known (2 parameters) */
    int f32;                    /* samples stored as float (noisy streams: quantization << noise) */
    double drift_hz_per_s;      /* sense frequency drift (f0 steps every drift_step_s) */
    double drift_step_s;
} stream_info;

/* Samples of a stream: exactly one of f64/f32 is non-NULL. */
typedef struct stream_data {
    double *f64;
    float *f32;
} stream_data;

int stream_write(const char *path, const stream_info *info, const double *x);
/* Returns 0 and malloc'ed samples (stream_free()), or -1. */
int stream_read(const char *path, stream_info *info, stream_data *d);
void stream_free(stream_data *d);

/* Find "name" among argv-style paths ending in "/name.stream". */
const char *stream_path(int argc, char **argv, const char *name);

#endif
