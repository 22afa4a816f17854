/* mmg_create / mmg_destroy: the only allocation in the runtime. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "core/internal.h"

MMG_API int mmg_create(const mmg_config *cfg, mmg **out)
{
    mmg_config full;
    mmg_chain ch;
    mmg_plant pl;
    size_t need, table_off, ring_off;
    uintptr_t base, al;
    void *mem;
    int rc;

    if (out)
        *out = NULL;
    if (!cfg || !out)
        return MMG_E_NULL;
    rc = mmg__config_import(cfg, &full);
    if (rc != MMG_OK)
        return rc;
    rc = mmg__config_validate(&full, &ch, &pl, NULL, 0);
    if (rc != MMG_OK)
        return rc;
    need = mmg__handle_layout(&full, &ch, &table_off, &ring_off);
    /* malloc's alignment (alignof(max_align_t)) may be 8 on 32-bit targets:
     * over-allocate and align by hand, keeping the original pointer just
     * below the handle. */
    mem = malloc(need + MMG_ALIGNMENT + sizeof(void *));
    if (!mem)
        return MMG_E_NOMEM;
    base = (uintptr_t)mem + sizeof(void *);
    al = (base + (MMG_ALIGNMENT - 1)) & ~(uintptr_t)(MMG_ALIGNMENT - 1);
    memcpy((unsigned char *)al - sizeof(void *), &mem, sizeof(void *));
    mmg__handle_build((void *)al, &full, &ch, &pl);
    ((mmg *)al)->heap = 1;
    *out = (mmg *)al;
    return MMG_OK;
}

MMG_API void mmg_destroy(mmg *h)
{
    void *orig;
    /* caller memory is the caller's: not even the magic is touched */
    if (!h || h->magic != MMG_HANDLE_MAGIC || !h->heap)
        return;
    h->magic = 0;
    memcpy(&orig, (unsigned char *)h - sizeof(void *), sizeof(void *));
    free(orig);
}

