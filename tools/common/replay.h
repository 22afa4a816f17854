/* Opening a recording for replay, shared by mmg-azimuth and mmg-allan:
 * where the sidecar and the data are, the sidecar parsed, the data's size
 * checked against it before any work. */
#ifndef MMG_TOOLS_REPLAY_H
#define MMG_TOOLS_REPLAY_H

#include "recording.h"

typedef struct mmg_replay {
    mmg_rec_sidecar *sc;   /* heap; defaults (one event at 0, β = 0) without a sidecar */
    int have_sidecar;
    char sidecar_path[MMG_REC_PATH_MAX + 8];
    char data_path[2 * MMG_REC_PATH_MAX + 8];
    int encoding;
    unsigned long long expected; /* samples the data must hold */
    int have_expected;
} mmg_replay;

/**
 * Locate and parse. input: NAME.f32 / NAME.csv (sidecar NAME.json), the sidecar itself (.json), or
 * "-" (stdin). sidecar: explicit path or NULL; no_sidecar: config from flags only; encoding: -1 or a
 * forced MMG_REC_* (must match the sidecar). Returns 0, or an exit code (EXIT_USAGE / EXIT_DATA) with
 * the one-line reason in err. Release with mmg_replay_free().
 */
int mmg_replay_open(mmg_replay *r, const char *input, const char *sidecar, int no_sidecar, int encoding,
                    int quiet, char *err, size_t cap);
/**
 * For a data file: its size against the sidecar (truncated, not a whole number of float32
 * samples, more samples than the sidecar says, empty). Sets expected for f32 files without a
 * sidecar. Returns 0 or EXIT_DATA with err.
 */
int mmg_replay_check_size(mmg_replay *r, char *err, size_t cap);
void mmg_replay_free(mmg_replay *r);
/** "stdin" or the data path, for messages. */
const char *mmg_replay_data_name(const mmg_replay *r);

#endif
