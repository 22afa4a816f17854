#include "tp.h"

#include <string.h>

static unsigned n_pass, n_fail;

void tp_puts(const char *s) { tp_write(s, strlen(s)); }
void tp_nl(void) { tp_write("\n", 1); }

void tp_put_uint(unsigned long long v)
{
    char b[24];
    int n = 0;
    do {
        b[sizeof(b) - 1 - (size_t)n++] = (char)('0' + (int)(v % 10u));
        v /= 10u;
    } while (v);
    tp_write(b + sizeof(b) - (size_t)n, (size_t)n);
}

void tp_put_int(long long v)
{
    if (v < 0) {
        tp_write("-", 1);
        tp_put_uint((unsigned long long)(-(v + 1)) + 1u);
    } else {
        tp_put_uint((unsigned long long)v);
    }
}

void tp_put_hex64(uint64_t v)
{
    char b[18];
    int i;
    b[0] = '0';
    b[1] = 'x';
    for (i = 0; i < 16; i++)
        b[2 + i] = "0123456789abcdef"[(v >> (60 - 4 * i)) & 0xfu];
    tp_write(b, sizeof(b));
}

/* Fixed-point with `decimals` digits (|x| < 9e15 / 10^decimals): exact
 * integer arithmetic after one rounding, so host and target print the
 * same text for the same double. */
void tp_put_fix(double x, int decimals)
{
    double scale = 1.0, r;
    unsigned long long ip, fp, pw = 1;
    int i;
    char d[20];
    if (x != x) {
        tp_puts("nan");
        return;
    }
    if (x < 0.0) {
        tp_write("-", 1);
        x = -x;
    }
    for (i = 0; i < decimals; i++) {
        scale *= 10.0;
        pw *= 10u;
    }
    if (!(x * scale < 9e15)) {
        tp_puts(x > 1e300 ? "inf" : "big");
        return;
    }
    r = x * scale + 0.5;
    ip = (unsigned long long)r;
    fp = ip % pw;
    tp_put_uint(ip / pw);
    if (decimals > 0) {
        tp_write(".", 1);
        for (i = decimals - 1; i >= 0; i--) {
            d[i] = (char)('0' + (int)(fp % 10u));
            fp /= 10u;
        }
        tp_write(d, (size_t)decimals);
    }
}

void tp_put_dbl(double x)
{
    /* d.dddddddde±XX by exact scaling with powers of ten; good enough for
     * reading, the comparison uses the hex bits */
    int e = 0;
    if (x != x || x == 0.0 || x > 1e300 || x < -1e300) {
        tp_put_fix(x, 0);
        return;
    }
    if (x < 0.0) {
        tp_write("-", 1);
        x = -x;
    }
    while (x >= 10.0) {
        x /= 10.0;
        e++;
    }
    while (x < 1.0) {
        x *= 10.0;
        e--;
    }
    if (x * 1e8 + 0.5 >= 1e9) { /* rounding carries into a new digit */
        x /= 10.0;
        e++;
    }
    tp_put_fix(x, 8);
    tp_write("e", 1);
    if (e >= 0)
        tp_write("+", 1);
    tp_put_int(e);
}

int tp_check(int cond, const char *what)
{
    if (cond)
        n_pass++;
    else
        n_fail++;
    tp_puts(cond ? "ok " : "FAIL ");
    tp_put_uint(n_pass + n_fail);
    tp_write(" ", 1);
    tp_puts(what);
    tp_nl();
    return cond;
}

void tp_value(const char *name, double x, const char *tol)
{
    uint64_t bits;
    memcpy(&bits, &x, sizeof(bits));
    tp_puts("V ");
    tp_puts(name);
    tp_write(" ", 1);
    tp_put_hex64(bits);
    tp_write(" ", 1);
    tp_puts(tol);
    tp_puts(" # ");
    tp_put_dbl(x);
    tp_nl();
}

void tp_value_u64(const char *name, uint64_t v)
{
    tp_puts("V ");
    tp_puts(name);
    tp_write(" ", 1);
    tp_put_hex64(v);
    tp_puts(" int # ");
    tp_put_uint(v);
    tp_nl();
}

void tp_value_info_u64(const char *name, uint64_t v)
{
    tp_puts("V ");
    tp_puts(name);
    tp_write(" ", 1);
    tp_put_hex64(v);
    tp_puts(" infoint\n");
}

void tp_value_hash(const char *name, uint64_t v)
{
    if (TP_SOFT_DOUBLE)
        tp_value_info_u64(name, v);
    else
        tp_value_u64(name, v);
}

unsigned tp_failed(void) { return n_fail; }

int tp_summary(void)
{
    tp_puts("tests: ");
    tp_put_uint(n_pass);
    tp_puts(" passed, ");
    tp_put_uint(n_fail);
    tp_puts(" failed (");
    tp_puts(tp_platform());
    tp_puts(")\n");
    return n_fail ? 1 : 0;
}
