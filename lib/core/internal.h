/* The runtime handle. Everything lives in one block: the struct, then the
 * mixer phasor table, then the optional output ring. */
#ifndef MMG_CORE_INTERNAL_H
#define MMG_CORE_INTERNAL_H

#include <stdint.h>

#include "dsp/biquad.h"
#include "dsp/chain.h"
#include "dsp/frontend.h"
#include "estim/lsq.h"
#include "estim/positions.h"
#include "estim/segment.h"
#include "mmg/mmg.h"
#include "model/plant.h"
#include "table/table.h"

#define MMG_HANDLE_MAGIC 0x4d4d4731u /* "MMG1" */

/* Size of the config and azimuth structs as DESIGN section 5 pins them
 * (the oldest layout any caller can have). */
#define MMG_CONFIG_SIZE_V0 (offsetof(mmg_config, target_sigma_rad) + sizeof(double))
#define MMG_AZIMUTH_SIZE_V0 (offsetof(mmg_azimuth, positions) + sizeof(unsigned))

struct mmg {
    uint32_t magic;
    int heap;                 /* memory from mmg_create(): freed by mmg_destroy() */
    mmg_config cfg;           /* full-size copy, defaults past the caller's prefix */
    mmg_chain chain;
    mmg_plant plant;          /* current plant model (config, or table at temperature) */
    mmg_lsq_gains gains;      /* chain and plant gains of the current model */
    mmg_cplx gstep[2];        /* transient regressor multipliers per output */
    double delta_hz;          /* beat frequency Δ/2π */
    double t_dec;             /* decimated sample period, s */
    uint64_t settle_start;    /* outputs skipped after create/reset */
    uint64_t settle_position; /* outputs skipped after mmg_set_position() */
    uint64_t blank_len;       /* outputs excluded after a long gap of lost samples */
    uint64_t short_gap;       /* longest gap (outputs) bridged without blanking */
    mmg_u128 inc_drive, beat_step, beat_first;

    /* stream state (cleared by reset) */
    mmg_frontend fe;
    mmg_iir_state iir;
    uint64_t samples, rejected;
    uint64_t out_index;       /* decimated outputs emitted */
    mmg_u128 beat_phase;      /* exact beat phase at the next output */
    mmg_cplx ephasor, estep;
    mmg_cplx yhist[2];
    int gap;
    uint64_t blank_until;

    /* current position segment */
    double beta, roll, pitch;
    uint64_t seg_first;       /* first output index this segment may use */
    int seg_started;
    mmg_lsq lsq;
    mmg_positions pos;

    /* output ring */
    mmg_output *ring;
    uint32_t ring_cap, ring_head, ring_count;
    unsigned long long ring_dropped;

    /* calibration */
    mmg_table_view table;     /* valid when table.loaded */
    double temperature;
    double tdot;              /* temperature rate estimate, °C/s (drift correction) */
    double t_anchor_c, t_anchor_s; /* last temperature and sample time the rate was taken from */
    int t_anchored;
};

/* Copy a caller's config (any accepted struct_size) into a full struct.
 * Returns MMG_OK or MMG_E_NULL / MMG_E_STRUCT_SIZE. */
int mmg__config_import(const mmg_config *user, mmg_config *full);

/* Validate a full config; on success fill the chain design and plant.
 * chain, plant and fl may be NULL; without a chain the costly noise factor
 * is not computed. fl receives the Floquet analysis (also when unstable). */
int mmg__config_validate_fl(const mmg_config *c, mmg_chain *chain, mmg_plant *plant,
                            mmg_floquet *fl, char *msg, size_t cap);
#define mmg__config_validate(c, chain, plant, msg, cap)                                   \
    mmg__config_validate_fl((c), (chain), (plant), NULL, (msg), (cap))

/* Sense parameters of a config in rad/s units. */
void mmg__config_sense(const mmg_config *c, mmg_sense *p);

/* Every grid point of a parsed table is stable and carries the responses
 * this library computes for it under config c (drive/pump/rates).
 * Returns MMG_OK, MMG_E_CAL_FIELD or MMG_E_THRESHOLD. */
int mmg__table_validate_points(const mmg_config *c, const mmg_table_view *v);

/* Bytes of a handle and the offsets of its table and ring. */
size_t mmg__handle_layout(const mmg_config *c, const mmg_chain *ch, size_t *table_off,
                          size_t *ring_off);

/* Build a handle in suitably sized and aligned memory from a validated config. */
void mmg__handle_build(void *mem, const mmg_config *full, const mmg_chain *ch, const mmg_plant *pl);

/* Recompute the estimator context after the plant changed. */
void mmg__handle_set_plant(mmg *h, const mmg_plant *plant);

#endif
