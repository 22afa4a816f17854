/* mmg_footprint and mmg_create_in: a handle in caller-provided memory,
 * with no allocation at all (firmware). */
#include <mmg/mmg.h>
#include <stdio.h>

/* static, aligned to MMG_ALIGNMENT; 8 KiB covers the default profile (3.8 KiB) */
static _Alignas(MMG_ALIGNMENT) unsigned char handle_mem[8192];

int main(void)
{
    mmg_config cfg;
    mmg *h;
    size_t need;
    int rc;

    mmg_config_init(&cfg);
    need = mmg_footprint(&cfg);                  /* 0 if cfg is invalid */
    if (need == 0 || need > sizeof handle_mem) {
        printf("footprint %zu bytes does not fit\n", need);
        return 1;
    }

    /* the errors: too small, and misaligned */
    rc = mmg_create_in(handle_mem, need - 1, &cfg, &h);
    printf("%zu bytes: %s\n", need - 1, mmg_strerror(rc));
    if (rc != MMG_E_BUFFER)
        return 1;
    rc = mmg_create_in(handle_mem + 8, sizeof handle_mem - 8, &cfg, &h);
    printf("offset 8: %s\n", mmg_strerror(rc));
    if (rc != MMG_E_ALIGN)
        return 1;

    rc = mmg_create_in(handle_mem, sizeof handle_mem, &cfg, &h);
    if (rc != MMG_OK)
        return 1;
    printf("handle in a static buffer: %zu of %zu bytes used\n", need, sizeof handle_mem);
    /* ... feed and read as with mmg_create(); the memory must stay put ... */
    mmg_destroy(h);                              /* does nothing for mmg_create_in handles */
    return 0;
}
