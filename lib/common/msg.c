#include "common/msg.h"

#include <math.h>

void mmg_msg_init(mmg_msg *m, char *buf, size_t cap)
{
    m->buf = buf;
    m->cap = buf ? cap : 0;
    m->len = 0;
    if (m->cap)
        m->buf[0] = '\0';
}

static void put(mmg_msg *m, char c)
{
    if (m->len + 1 < m->cap) {
        m->buf[m->len++] = c;
        m->buf[m->len] = '\0';
    }
}

void mmg_msg_str(mmg_msg *m, const char *s)
{
    while (s && *s)
        put(m, *s++);
}

void mmg_msg_int(mmg_msg *m, long v)
{
    char tmp[24];
    int n = 0;
    unsigned long u;
    if (v < 0) {
        put(m, '-');
        u = (unsigned long)(-(v + 1)) + 1u;
    } else {
        u = (unsigned long)v;
    }
    do {
        tmp[n++] = (char)('0' + (int)(u % 10u));
        u /= 10u;
    } while (u && n < 23);
    while (n)
        put(m, tmp[--n]);
}

void mmg_msg_dbl(mmg_msg *m, double x)
{
    char dig[10];
    double ax, mant;
    int e, i, nd, point;
    long long q;

    if (isnan(x)) {
        mmg_msg_str(m, "nan");
        return;
    }
    if (x < 0.0 || (x == 0.0 && signbit(x))) {
        put(m, '-');
        x = -x;
    }
    if (isinf(x)) {
        mmg_msg_str(m, "inf");
        return;
    }
    if (x == 0.0) {
        put(m, '0');
        return;
    }
    /* decimal exponent by scaling (no log10/pow: they would pull ~6 KB of
     * libm into firmware for the sake of error messages) */
    ax = x;
    e = 0;
    mant = ax;
    while (mant >= 1e16) {
        mant *= 1e-16;
        e += 16;
    }
    while (mant >= 10.0) {
        mant *= 0.1;
        e++;
    }
    while (mant < 1e-16) {
        mant *= 1e16;
        e -= 16;
    }
    while (mant < 1.0) {
        mant *= 10.0;
        e--;
    }
    q = (long long)floor(mant * 1e8 + 0.5); /* 9 significant digits */
    if (q >= 1000000000LL) {
        q /= 10;
        e++;
    }
    if (q < 100000000LL) {
        q *= 10;
        e--;
    }
    for (i = 8; i >= 0; i--) {
        dig[i] = (char)('0' + (int)(q % 10));
        q /= 10;
    }
    nd = 9;
    while (nd > 1 && dig[nd - 1] == '0')
        nd--;
    if (e >= -4 && e < 9) {
        if (e < 0) {
            put(m, '0');
            put(m, '.');
            for (i = 0; i < -e - 1; i++)
                put(m, '0');
            for (i = 0; i < nd; i++)
                put(m, dig[i]);
        } else {
            point = e + 1;
            for (i = 0; i < point; i++)
                put(m, i < nd ? dig[i] : '0');
            if (nd > point) {
                put(m, '.');
                for (i = point; i < nd; i++)
                    put(m, dig[i]);
            }
        }
    } else {
        put(m, dig[0]);
        if (nd > 1) {
            put(m, '.');
            for (i = 1; i < nd; i++)
                put(m, dig[i]);
        }
        put(m, 'e');
        if (e < 0) {
            put(m, '-');
            e = -e;
        } else {
            put(m, '+');
        }
        if (e < 10)
            put(m, '0');
        mmg_msg_int(m, e);
    }
}
