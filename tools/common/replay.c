/* Opening a recording for replay (see replay.h). */
#include "replay.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

int mmg_replay_open(mmg_replay *r, const char *input, const char *sidecar, int no_sidecar, int encoding,
                    int quiet, char *err, size_t cap)
{
    (void)quiet; /* reserved for notes; errors are always reported */
    memset(r, 0, sizeof(*r));
    r->sc = malloc(sizeof(*r->sc));
    if (!r->sc) {
        snprintf(err, cap, "out of memory");
        return 1;
    }
    mmg_rec_sidecar_init(r->sc);
    if (no_sidecar && sidecar) {
        snprintf(err, cap, "--sidecar and --no-sidecar exclude each other");
        return EXIT_USAGE;
    }
    snprintf(r->data_path, sizeof(r->data_path), "%s", input);
    if (!no_sidecar && !sidecar) {
        if (strcmp(input, "-") == 0) {
            snprintf(err, cap, "reading stdin: give --sidecar FILE, or --no-sidecar with the config flags");
            return EXIT_USAGE;
        }
        if (mmg_rec_has_ext(input, ".json")) {
            sidecar = input;
            r->data_path[0] = '\0'; /* named by the sidecar */
        } else {
            char base[MMG_REC_PATH_MAX];
            if (mmg_rec_strip_ext(input, base, sizeof(base))) {
                snprintf(err, cap, "path too long: %s", input);
                return EXIT_USAGE;
            }
            snprintf(r->sidecar_path, sizeof(r->sidecar_path), "%s.json", base);
            if (mmg_rec_file_size(r->sidecar_path) < 0) {
                snprintf(err, cap, "%s: no sidecar %s (give --sidecar FILE, or --no-sidecar to take the config "
                         "from the flags)", input, r->sidecar_path);
                return EXIT_DATA;
            }
            sidecar = r->sidecar_path;
        }
    }
    if (sidecar) {
        char *text, msg[448];
        size_t len;
        int rc;
        if (sidecar != r->sidecar_path)
            snprintf(r->sidecar_path, sizeof(r->sidecar_path), "%s", sidecar);
        if (mmg_rec_read_file(r->sidecar_path, MMG_REC_MAX_SIDECAR, &text, &len, msg, sizeof(msg))) {
            snprintf(err, cap, "%s", msg);
            return EXIT_DATA;
        }
        rc = mmg_rec_parse_sidecar(text, len, r->sc, msg, sizeof(msg));
        free(text);
        if (rc) {
            snprintf(err, cap, "%s: %s", r->sidecar_path, msg);
            return EXIT_DATA;
        }
        r->have_sidecar = 1;
        if (!r->data_path[0]) {
            if (strcmp(r->sc->data, "-") == 0)
                snprintf(r->data_path, sizeof(r->data_path), "-");
            else if (mmg_rec_join_dir(r->sidecar_path, r->sc->data, r->data_path, sizeof(r->data_path))) {
                snprintf(err, cap, "%s: data path too long", r->sidecar_path);
                return EXIT_DATA;
            }
        }
        if (encoding >= 0 && encoding != r->sc->encoding) {
            snprintf(err, cap, "--format %s contradicts the sidecar's encoding \"%s\"", mmg_rec_encoding_name(encoding),
                     mmg_rec_encoding_name(r->sc->encoding));
            return EXIT_USAGE;
        }
        r->encoding = r->sc->encoding;
        r->expected = r->sc->samples;
        r->have_expected = 1;
    } else {
        r->encoding = encoding >= 0 ? encoding : mmg_rec_has_ext(input, ".csv") ? MMG_REC_CSV : MMG_REC_F32LE;
        r->sc->encoding = r->encoding;
    }
    return 0;
}

int mmg_replay_check_size(mmg_replay *r, char *err, size_t cap)
{
    long long size;
    if (strcmp(r->data_path, "-") == 0)
        return 0; /* a stream: counted while reading */
    size = mmg_rec_file_size(r->data_path);
    if (size < 0) {
        FILE *t = fopen(r->data_path, "rb");
        snprintf(err, cap, "cannot open %s: %s", r->data_path, t ? "not a regular file" : strerror(errno));
        if (t)
            fclose(t);
        return EXIT_DATA;
    }
    if (size == 0) {
        snprintf(err, cap, "%s: no samples (empty file)%s", r->data_path,
                 r->have_expected && r->expected ? "; truncated: the sidecar says there are samples" : "");
        return EXIT_DATA;
    }
    if (r->encoding == MMG_REC_F32LE) {
        unsigned long long have = (unsigned long long)size / 4u;
        const char *says = r->have_sidecar ? "the sidecar says" : "--samples says";
        if (size % 4) {
            snprintf(err, cap, "%s: truncated: %lld bytes is not a whole number of float32 samples%s", r->data_path,
                     size, r->have_sidecar ? "" : " (is it CSV? use --format csv)");
            return EXIT_DATA;
        }
        if (r->have_expected && have < r->expected) {
            snprintf(err, cap, "%s: truncated: %llu samples in the file, %s %llu", r->data_path, have, says,
                     r->expected);
            return EXIT_DATA;
        }
        if (r->have_expected && have > r->expected) {
            snprintf(err, cap, "%s: %s the data: %llu samples in the file, %s %llu", r->data_path,
                     r->have_sidecar ? "the sidecar disagrees with" : "--samples disagrees with", have, says,
                     r->expected);
            return EXIT_DATA;
        }
        r->expected = have;
        r->have_expected = 1;
    }
    return 0;
}

void mmg_replay_free(mmg_replay *r)
{
    free(r->sc);
    r->sc = NULL;
}

const char *mmg_replay_data_name(const mmg_replay *r)
{
    return strcmp(r->data_path, "-") ? r->data_path : "stdin";
}
