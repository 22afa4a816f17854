/* mmg_config_check on good and bad configurations: the return code and
 * the one-line reason, on the target's own libm and integer sizes. */
#include <math.h>
#include <string.h>

#include "mmg/mmg.h"
#include "tp.h"

static int contains(const char *s, const char *w) { return strstr(s, w) != NULL; }

/* check that cfg gives rc and a message naming `field` */
static void expect(const mmg_config *cfg, int rc_want, const char *field, const char *what)
{
    char msg[200];
    int rc;
    memset(msg, 'x', sizeof(msg));
    rc = mmg_config_check(cfg, msg, sizeof(msg));
    if (!tp_check(rc == rc_want && memchr(msg, '\0', sizeof(msg)) && contains(msg, field), what)) {
        tp_puts("I   rc ");
        tp_put_int(rc);
        tp_puts(" msg: ");
        tp_puts(memchr(msg, '\0', sizeof(msg)) ? msg : "(not terminated)");
        tp_nl();
    }
}

void t_config(void)
{
    mmg_config c, d;
    char msg[200], small[8];
    int rc;
    double mth = 0.0;

    tp_check(mmg_config_init(&c) == MMG_OK && c.struct_size == sizeof(mmg_config),
             "config: init fills struct_size");
    tp_check(mmg_config_init(NULL) == MMG_E_NULL, "config: init(NULL)");
    memset(msg, 'x', sizeof(msg));
    rc = mmg_config_check(&c, msg, sizeof(msg));
    tp_check(rc == MMG_OK && msg[0] == '\0', "config: default profile valid, empty message");
    tp_check(mmg_config_check(&c, NULL, 0) == MMG_OK, "config: msg may be NULL");
    tp_check(mmg_config_check(NULL, msg, sizeof(msg)) == MMG_E_NULL, "config: NULL config");

    d = c;
    d.struct_size = sizeof(mmg_config) + 8;
    expect(&d, MMG_E_STRUCT_SIZE, "struct_size", "config: unknown struct_size");
    /* the pinned prefix (DESIGN section 5) is a valid older layout */
    d = c;
    d.struct_size = offsetof(mmg_config, target_sigma_rad) + sizeof(double);
    tp_check(mmg_config_check(&d, NULL, 0) == MMG_OK, "config: V0 prefix layout accepted");

    d = c;
    d.sample_rate_hz = 7000.0;
    expect(&d, MMG_E_CONFIG, "sample_rate_hz", "config: f_s < 4 x drive");
    d = c;
    d.drive_freq_hz = (double)NAN;
    expect(&d, MMG_E_CONFIG, "drive_freq_hz", "config: NaN drive frequency");
    d = c;
    d.sense_q = 0.0;
    expect(&d, MMG_E_CONFIG, "sense_q", "config: Q = 0");
    d = c;
    d.pump_freq_hz = 4000.0;
    expect(&d, MMG_E_CONFIG, "pump_freq_hz", "config: zero beat frequency");
    d = c;
    d.method = 7;
    expect(&d, MMG_E_CONFIG, "method", "config: unknown method");
    d = c;
    d.filter_order = 3;
    expect(&d, MMG_E_CONFIG, "filter_order", "config: odd filter order");
    d = c;
    d.latitude_rad = 1.5707963;
    expect(&d, MMG_E_CONFIG, "latitude_rad", "config: latitude at the pole");

    /* parametric threshold: m_th = (4/ω0)·sqrt(a² + (ω_m/2 − ω0)²) */
    tp_check(mmg_threshold(&c, &mth) == MMG_OK && mth > 0.00205 && mth < 0.00207,
             "config: m_th of the default profile is 0.00206");
    d = c;
    d.pump_depth = 1.01 * mth;
    expect(&d, MMG_E_THRESHOLD, "m_th", "config: pump above threshold -> MMG_E_THRESHOLD");
    d.pump_depth = 0.9 * mth;
    tp_check(mmg_config_check(&d, NULL, 0) == MMG_OK, "config: pump at 0.9 m_th valid");

    /* the message is truncated, never overflows, always terminated */
    d = c;
    d.sample_rate_hz = 7000.0;
    memset(small, 'x', sizeof(small));
    rc = mmg_config_check(&d, small, sizeof(small));
    tp_check(rc == MMG_E_CONFIG && small[sizeof(small) - 1] == '\0' &&
                 strlen(small) == sizeof(small) - 1,
             "config: message truncated to cap");
    small[0] = 'x';
    rc = mmg_config_check(&d, small, 0);
    tp_check(rc == MMG_E_CONFIG && small[0] == 'x', "config: cap 0 writes nothing");

    tp_check(mmg_footprint(&d) == 0, "config: footprint of an invalid config is 0");
}
