/* mmg_config_init, mmg_config_check, mmg_create, mmg_destroy, mmg_strerror.
 *
 * Fill the default profile, change what differs, let mmg_config_check say
 * what is wrong with a bad configuration, then create (one malloc) and
 * destroy a handle. */
#include <mmg/mmg.h>
#include <stdio.h>

int main(void)
{
    mmg_config cfg;
    mmg *h = NULL;
    char why[200];
    int rc;

    mmg_config_init(&cfg);                       /* the default profile */
    cfg.latitude_rad = 55.79 * 3.14159265358979 / 180.0;

    /* a pump above the parametric threshold is refused, with the reason */
    cfg.pump_depth = 0.003;
    rc = mmg_config_check(&cfg, why, sizeof why);
    printf("pump_depth 0.003: %s (%d): %s\n", mmg_strerror(rc), rc, why);
    if (rc != MMG_E_THRESHOLD)
        return 1;
    rc = mmg_create(&cfg, &h);                   /* the same code, and h = NULL */
    if (rc != MMG_E_THRESHOLD || h != NULL)
        return 1;

    cfg.pump_depth = 0.001;                      /* back below m_th = 0.00206 */
    rc = mmg_create(&cfg, &h);
    if (rc != MMG_OK) {
        mmg_config_check(&cfg, why, sizeof why);
        printf("mmg_create: %s: %s\n", mmg_strerror(rc), why);
        return 1;
    }
    printf("handle created: %zu bytes, library version %u\n", mmg_footprint(&cfg), mmg_version());
    mmg_destroy(h);                              /* NULL would be fine too */
    return 0;
}
