/* Handle lifecycle in caller memory: footprint, create_in, reset. The heap
 * variants live in heap.c, so that firmware which only uses caller memory
 * never references malloc or free. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "core/internal.h"
#include "dsp/nco.h"

static size_t align_up(size_t n) { return (n + (MMG_ALIGNMENT - 1)) & ~(size_t)(MMG_ALIGNMENT - 1); }

/* Layout: [struct mmg][phasor table][output ring] */
size_t mmg__handle_layout(const mmg_config *c, const mmg_chain *ch, size_t *table_off,
                          size_t *ring_off)
{
    size_t off = align_up(sizeof(struct mmg));
    *table_off = off;
    off = align_up(off + mmg_frontend_table_bytes(ch->n));
    *ring_off = off;
    off = align_up(off + (size_t)c->output_ring * sizeof(mmg_output));
    return off;
}

MMG_API size_t mmg_footprint(const mmg_config *cfg)
{
    mmg_config full;
    mmg_chain ch;
    size_t t, r;
    if (mmg__config_import(cfg, &full) != MMG_OK)
        return 0;
    if (mmg__config_validate(&full, &ch, NULL, NULL, 0) != MMG_OK)
        return 0;
    return mmg__handle_layout(&full, &ch, &t, &r);
}

static uint64_t outputs_for(double seconds, double fdec)
{
    double n = ceil(seconds * fdec);
    if (!(n >= 0.0))
        return 0;
    if (n > 1.8e19)
        return UINT64_MAX;
    return (uint64_t)n;
}

void mmg__handle_set_plant(mmg *h, const mmg_plant *plant)
{
    int j;
    /* data already in the segment keep the gains they were taken with; the
     * transient modes of a running segment stay as they started */
    if (h->seg_started)
        mmg_lsq_new_gains(&h->lsq, &h->gains);
    h->plant = *plant;
    h->gains.g_dc = plant->g_dc;
    h->gains.g_beat = plant->g_beat;
    for (j = 0; j < 2; j++)
        h->gstep[j] = j < plant->ntr ? mmg_cexp(mmg_cscale(plant->lambda[j], h->t_dec))
                                     : mmg_c(0.0, 0.0);
}

static void stream_reset(mmg *h)
{
    mmg_frontend_reset(&h->fe);
    mmg_iir_reset(&h->iir);
    h->samples = 0;
    h->rejected = 0;
    h->out_index = 0;
    h->beat_phase = h->beat_first;
    h->ephasor = mmg_cexpi(mmg_nco_angle(h->beat_phase));
    h->yhist[0] = h->yhist[1] = mmg_c(0.0, 0.0);
    h->gap = 0;
    h->blank_until = 0;
    h->beta = 0.0;
    h->roll = 0.0;
    h->pitch = 0.0;
    h->seg_first = h->settle_start;
    h->seg_started = 0;
    memset(&h->lsq, 0, sizeof(h->lsq));
    mmg_positions_clear(&h->pos);
    h->ring_head = 0;
    h->ring_count = 0;
    h->ring_dropped = 0;
    h->t_anchored = 0; /* the drift rate restarts with the clock */
    h->tdot = 0.0;
}

/* Build a handle in mem (already checked for size and alignment) from a
 * validated config. */
void mmg__handle_build(void *mem, const mmg_config *full, const mmg_chain *ch, const mmg_plant *pl)
{
    mmg *h = (mmg *)mem;
    mmg_u128 inc_pump, inc_beat;
    size_t table_off, ring_off;

    mmg__handle_layout(full, ch, &table_off, &ring_off);
    memset(h, 0, sizeof(*h));
    h->magic = MMG_HANDLE_MAGIC;
    h->cfg = *full;
    h->chain = *ch;
    h->delta_hz = full->pump_freq_hz - 2.0 * full->drive_freq_hz;
    h->t_dec = (double)ch->n / full->sample_rate_hz;

    mmg_nco_increment(full->drive_freq_hz, full->sample_rate_hz, &h->inc_drive);
    mmg_nco_increment(full->pump_freq_hz, full->sample_rate_hz, &inc_pump);
    /* beat phase (ω_m − 2Ω)t from the same exact increments as the references */
    inc_beat = mmg_u128_sub(inc_pump, mmg_u128_add(h->inc_drive, h->inc_drive));
    h->beat_step = mmg_u128_mul(inc_beat, (uint64_t)ch->n);
    h->beat_first = mmg_u128_mul(inc_beat, (uint64_t)(ch->n - 1));
    h->estep = mmg_cexpi(mmg_nco_angle(h->beat_step));
    mmg_frontend_init(&h->fe, ch->n, h->inc_drive, full->drive_phase_rad,
                      (double *)((unsigned char *)mem + table_off));

    h->gains.H[0] = mmg_chain_response(ch, 0.0);
    h->gains.H[1] = mmg_chain_response(ch, h->delta_hz);
    h->gains.H[2] = mmg_chain_response(ch, -h->delta_hz);
    mmg__handle_set_plant(h, pl);

    /* Settling: the filter must forget the start (to 1e-7); the mechanical
     * transient is modelled by the regression, but three time constants
     * keep its leftover small where the model is only approximate. */
    h->settle_start = outputs_for(fmax(ch->t_filter, 3.0 / pl->slow_rate), ch->fdec);
    h->settle_position = outputs_for(full->position_settle_s + ch->t_filter, ch->fdec);
    h->blank_len = outputs_for(ch->t_filter, ch->fdec);
    /* Lost samples are bridged by a linear stand-in; over 5 ms its error on
     * the slowly varying z is ~(2π·Δ·5 ms)²/2 (1e-4 of the beat term at
     * 0.5 Hz) and it stays out of the regression, so the IIR's memory of it
     * is negligible. Longer gaps are blanked for a filter settling time. */
    h->short_gap = outputs_for(0.005, ch->fdec);
    if (h->short_gap < 3)
        h->short_gap = 3;

    h->ring = full->output_ring > 0 ? (mmg_output *)((unsigned char *)mem + ring_off) : NULL;
    h->ring_cap = (uint32_t)full->output_ring;
    h->temperature = (double)NAN;
    stream_reset(h);
}

MMG_API int mmg_create_in(void *mem, size_t size, const mmg_config *cfg, mmg **out)
{
    mmg_config full;
    mmg_chain ch;
    mmg_plant pl;
    size_t table_off, ring_off;
    int rc;

    if (out)
        *out = NULL;
    if (!mem || !cfg || !out)
        return MMG_E_NULL;
    if (((uintptr_t)mem) % MMG_ALIGNMENT != 0)
        return MMG_E_ALIGN;
    rc = mmg__config_import(cfg, &full);
    if (rc != MMG_OK)
        return rc;
    rc = mmg__config_validate(&full, &ch, &pl, NULL, 0);
    if (rc != MMG_OK)
        return rc;
    if (size < mmg__handle_layout(&full, &ch, &table_off, &ring_off))
        return MMG_E_BUFFER;
    mmg__handle_build(mem, &full, &ch, &pl);
    *out = (mmg *)mem;
    return MMG_OK;
}

MMG_API int mmg_reset(mmg *h)
{
    if (!h)
        return MMG_E_NULL;
    stream_reset(h);
    return MMG_OK;
}
