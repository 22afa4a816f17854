/* Strict RFC 8259 reader (see json.h for the rules and why). */
#include "json.h"

#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct parser {
    const unsigned char *s;
    size_t len, pos;
    unsigned line;
    size_t line_start;
    mmg_json_doc *d;
    char *err;
    size_t errcap;
    int failed;
} parser;

#if defined(__GNUC__)
__attribute__((format(printf, 2, 3)))
#endif
static void fail(parser *p, const char *fmt, ...)
{
    /* the first error is the one that explains the input: keep it */
    if (p->failed)
        return;
    p->failed = 1;
    if (p->err && p->errcap) {
        va_list ap;
        int k = snprintf(p->err, p->errcap, "line %u, column %lu: ", p->line,
                         (unsigned long)(p->pos - p->line_start + 1));
        if (k >= 0 && (size_t)k < p->errcap) {
            va_start(ap, fmt);
            vsnprintf(p->err + k, p->errcap - (size_t)k, fmt, ap);
            va_end(ap);
        }
    }
}

static void skip_ws(parser *p)
{
    while (p->pos < p->len) {
        unsigned char c = p->s[p->pos];
        if (c == '\n') {
            p->line++;
            p->line_start = p->pos + 1;
        } else if (c != ' ' && c != '\t' && c != '\r') {
            return;
        }
        p->pos++;
    }
}

static size_t new_node(parser *p, mmg_json_type t)
{
    mmg_json_doc *d = p->d;
    mmg_json_node *nd;
    if (d->n == d->cap) {
        size_t cap = d->cap ? 2 * d->cap : 64;
        mmg_json_node *nn;
        if (cap > ((size_t)-1) / sizeof(*nn)) {
            fail(p, "out of memory");
            return MMG_JSON_NONE;
        }
        nn = realloc(d->nodes, cap * sizeof(*nn));
        if (!nn) {
            fail(p, "out of memory");
            return MMG_JSON_NONE;
        }
        d->nodes = nn;
        d->cap = cap;
    }
    nd = &d->nodes[d->n];
    memset(nd, 0, sizeof(*nd));
    nd->type = t;
    nd->child = nd->next = MMG_JSON_NONE;
    nd->line = p->line;
    nd->col = (unsigned)(p->pos - p->line_start + 1);
    return d->n++;
}

/* Append one decoded byte; the buffer was sized from the input so that it
 * cannot overflow, but check anyway: a bug here must not become a write
 * past the end. */
static int put(parser *p, unsigned char c)
{
    mmg_json_doc *d = p->d;
    if (d->slen >= d->scap) {
        fail(p, "internal error: string buffer exhausted");
        return -1;
    }
    d->strings[d->slen++] = (char)c;
    return 0;
}

static int hex4(parser *p, unsigned *out)
{
    unsigned v = 0;
    int i;
    if (p->len - p->pos < 4) {
        fail(p, "truncated \\u escape");
        return -1;
    }
    for (i = 0; i < 4; i++) {
        unsigned char c = p->s[p->pos + (size_t)i];
        unsigned h;
        if (c >= '0' && c <= '9')
            h = (unsigned)(c - '0');
        else if (c >= 'a' && c <= 'f')
            h = (unsigned)(c - 'a' + 10);
        else if (c >= 'A' && c <= 'F')
            h = (unsigned)(c - 'A' + 10);
        else {
            fail(p, "bad hex digit in \\u escape");
            return -1;
        }
        v = v * 16u + h;
    }
    p->pos += 4;
    *out = v;
    return 0;
}

static int put_utf8(parser *p, unsigned cp)
{
    if (cp < 0x80)
        return put(p, (unsigned char)cp);
    if (cp < 0x800)
        return put(p, (unsigned char)(0xC0 | (cp >> 6))) || put(p, (unsigned char)(0x80 | (cp & 0x3F)));
    if (cp < 0x10000)
        return put(p, (unsigned char)(0xE0 | (cp >> 12))) ||
               put(p, (unsigned char)(0x80 | ((cp >> 6) & 0x3F))) ||
               put(p, (unsigned char)(0x80 | (cp & 0x3F)));
    return put(p, (unsigned char)(0xF0 | (cp >> 18))) || put(p, (unsigned char)(0x80 | ((cp >> 12) & 0x3F))) ||
           put(p, (unsigned char)(0x80 | ((cp >> 6) & 0x3F))) || put(p, (unsigned char)(0x80 | (cp & 0x3F)));
}

/* Length of a valid UTF-8 sequence starting at s[0] (at most n bytes), or 0. */
static size_t utf8_len(const unsigned char *s, size_t n)
{
    unsigned char c = s[0];
    size_t k, i;
    unsigned char lo = 0x80, hi = 0xBF;
    if (c < 0x80)
        return 1;
    if (c >= 0xC2 && c <= 0xDF)
        k = 2;
    else if (c >= 0xE0 && c <= 0xEF) {
        k = 3;
        if (c == 0xE0)
            lo = 0xA0; /* overlong */
        if (c == 0xED)
            hi = 0x9F; /* UTF-16 surrogates */
    } else if (c >= 0xF0 && c <= 0xF4) {
        k = 4;
        if (c == 0xF0)
            lo = 0x90;
        if (c == 0xF4)
            hi = 0x8F; /* beyond U+10FFFF */
    } else
        return 0;
    if (n < k)
        return 0;
    if (s[1] < lo || s[1] > hi)
        return 0;
    for (i = 2; i < k; i++)
        if (s[i] < 0x80 || s[i] > 0xBF)
            return 0;
    return k;
}

/* Parse a string at p->pos (on the opening quote); *off and *slen receive the
 * decoded, NUL-terminated bytes in doc->strings. */
static int parse_string(parser *p, size_t *off, size_t *slen)
{
    mmg_json_doc *d = p->d;
    size_t start = d->slen;
    p->pos++; /* opening quote */
    for (;;) {
        unsigned char c;
        if (p->pos >= p->len) {
            fail(p, "unterminated string");
            return -1;
        }
        c = p->s[p->pos];
        if (c == '"') {
            p->pos++;
            break;
        }
        if (c < 0x20) {
            fail(p, "control character 0x%02x in a string (escape it)", c);
            return -1;
        }
        if (c == '\\') {
            unsigned char e;
            p->pos++;
            if (p->pos >= p->len) {
                fail(p, "unterminated string");
                return -1;
            }
            e = p->s[p->pos++];
            switch (e) {
            case '"': if (put(p, '"')) return -1; break;
            case '\\': if (put(p, '\\')) return -1; break;
            case '/': if (put(p, '/')) return -1; break;
            case 'b': if (put(p, '\b')) return -1; break;
            case 'f': if (put(p, '\f')) return -1; break;
            case 'n': if (put(p, '\n')) return -1; break;
            case 'r': if (put(p, '\r')) return -1; break;
            case 't': if (put(p, '\t')) return -1; break;
            case 'u': {
                unsigned cp, lo;
                if (hex4(p, &cp))
                    return -1;
                if (cp == 0) {
                    fail(p, "\\u0000 is not allowed in strings");
                    return -1;
                }
                if (cp >= 0xDC00 && cp <= 0xDFFF) {
                    fail(p, "lone low surrogate \\u%04X", cp);
                    return -1;
                }
                if (cp >= 0xD800 && cp <= 0xDBFF) {
                    if (p->len - p->pos < 2 || p->s[p->pos] != '\\' || p->s[p->pos + 1] != 'u') {
                        fail(p, "high surrogate \\u%04X without its low half", cp);
                        return -1;
                    }
                    p->pos += 2;
                    if (hex4(p, &lo))
                        return -1;
                    if (lo < 0xDC00 || lo > 0xDFFF) {
                        fail(p, "high surrogate \\u%04X followed by \\u%04X", cp, lo);
                        return -1;
                    }
                    cp = 0x10000u + ((cp - 0xD800u) << 10) + (lo - 0xDC00u);
                }
                if (put_utf8(p, cp))
                    return -1;
                break;
            }
            default:
                p->pos--;
                fail(p, "bad escape '\\%c'", e >= 0x20 && e < 0x7F ? (char)e : '?');
                return -1;
            }
            continue;
        }
        {
            size_t k = utf8_len(p->s + p->pos, p->len - p->pos), i;
            if (!k) {
                fail(p, "invalid UTF-8 in a string");
                return -1;
            }
            for (i = 0; i < k; i++)
                if (put(p, p->s[p->pos + i]))
                    return -1;
            p->pos += k;
        }
    }
    *slen = d->slen - start;
    if (put(p, 0))
        return -1;
    *off = start;
    return 0;
}

static int is_digit(unsigned char c) { return c >= '0' && c <= '9'; }

static size_t parse_number(parser *p)
{
    size_t start = p->pos, i, n;
    char buf[MMG_JSON_MAX_NUMBER + 1];
    char *end = NULL;
    double v;
    size_t idx;
    const unsigned char *s = p->s;
    i = p->pos;
    if (i < p->len && s[i] == '-')
        i++;
    if (i >= p->len || !is_digit(s[i])) {
        p->pos = i;
        fail(p, "bad number: digit expected");
        return MMG_JSON_NONE;
    }
    if (s[i] == '0') {
        i++;
        if (i < p->len && is_digit(s[i])) {
            p->pos = i;
            fail(p, "bad number: leading zero");
            return MMG_JSON_NONE;
        }
    } else {
        while (i < p->len && is_digit(s[i]))
            i++;
    }
    if (i < p->len && s[i] == '.') {
        i++;
        if (i >= p->len || !is_digit(s[i])) {
            p->pos = i;
            fail(p, "bad number: digit expected after '.'");
            return MMG_JSON_NONE;
        }
        while (i < p->len && is_digit(s[i]))
            i++;
    }
    if (i < p->len && (s[i] == 'e' || s[i] == 'E')) {
        i++;
        if (i < p->len && (s[i] == '+' || s[i] == '-'))
            i++;
        if (i >= p->len || !is_digit(s[i])) {
            p->pos = i;
            fail(p, "bad number: digit expected in the exponent");
            return MMG_JSON_NONE;
        }
        while (i < p->len && is_digit(s[i]))
            i++;
    }
    n = i - start;
    if (n > MMG_JSON_MAX_NUMBER) {
        fail(p, "number longer than %d characters", MMG_JSON_MAX_NUMBER);
        return MMG_JSON_NONE;
    }
    memcpy(buf, s + start, n);
    buf[n] = '\0';
    v = strtod(buf, &end);
    if (end != buf + n) {
        fail(p, "bad number '%s'", buf);
        return MMG_JSON_NONE;
    }
    if (!isfinite(v)) {
        fail(p, "number %s is out of the range of a double", buf);
        return MMG_JSON_NONE;
    }
    idx = new_node(p, MMG_JSON_NUMBER);
    if (idx == MMG_JSON_NONE)
        return idx;
    p->d->nodes[idx].number = v;
    p->d->nodes[idx].tok_off = start;
    p->d->nodes[idx].tok_len = n;
    p->pos = i;
    return idx;
}

static int literal(parser *p, const char *word)
{
    size_t n = strlen(word);
    if (p->len - p->pos < n || memcmp(p->s + p->pos, word, n) != 0)
        return 0;
    /* "trueX" is not "true" followed by garbage we can report better */
    if (p->len - p->pos > n) {
        unsigned char c = p->s[p->pos + n];
        if ((c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || is_digit(c) || c == '_')
            return 0;
    }
    p->pos += n;
    return 1;
}

static size_t parse_value(parser *p, unsigned depth);

static size_t parse_container(parser *p, unsigned depth, int is_object)
{
    size_t idx = new_node(p, is_object ? MMG_JSON_OBJECT : MMG_JSON_ARRAY), last = MMG_JSON_NONE;
    const char close = is_object ? '}' : ']';
    if (idx == MMG_JSON_NONE)
        return idx;
    if (depth >= MMG_JSON_MAX_DEPTH) {
        fail(p, "nested deeper than %d levels", MMG_JSON_MAX_DEPTH);
        return MMG_JSON_NONE;
    }
    p->pos++; /* '[' or '{' */
    skip_ws(p);
    if (p->pos < p->len && p->s[p->pos] == (unsigned char)close) {
        p->pos++;
        return idx;
    }
    for (;;) {
        size_t child, key = 0, klen = 0;
        unsigned kline = 0, kcol = 0;
        skip_ws(p);
        if (is_object) {
            if (p->pos >= p->len || p->s[p->pos] != '"') {
                fail(p, p->pos >= p->len ? "unexpected end of input: member name expected"
                                         : "member name (a string) expected");
                return MMG_JSON_NONE;
            }
            kline = p->line;
            kcol = (unsigned)(p->pos - p->line_start + 1);
            if (parse_string(p, &key, &klen))
                return MMG_JSON_NONE;
            skip_ws(p);
            if (p->pos >= p->len || p->s[p->pos] != ':') {
                fail(p, "':' expected after a member name");
                return MMG_JSON_NONE;
            }
            p->pos++;
            skip_ws(p);
        }
        child = parse_value(p, depth + 1);
        if (child == MMG_JSON_NONE)
            return MMG_JSON_NONE;
        if (is_object) {
            p->d->nodes[child].key = key;
            p->d->nodes[child].has_key = 1;
            p->d->nodes[child].line = kline;
            p->d->nodes[child].col = kcol;
        }
        if (last == MMG_JSON_NONE)
            p->d->nodes[idx].child = child;
        else
            p->d->nodes[last].next = child;
        last = child;
        p->d->nodes[idx].count++;
        skip_ws(p);
        if (p->pos >= p->len) {
            fail(p, "unexpected end of input: ',' or '%c' expected", close);
            return MMG_JSON_NONE;
        }
        if (p->s[p->pos] == ',') {
            p->pos++;
            skip_ws(p);
            if (p->pos < p->len && p->s[p->pos] == (unsigned char)close) {
                fail(p, "trailing comma");
                return MMG_JSON_NONE;
            }
            continue;
        }
        if (p->s[p->pos] == (unsigned char)close) {
            p->pos++;
            return idx;
        }
        fail(p, "',' or '%c' expected", close);
        return MMG_JSON_NONE;
    }
}

static size_t parse_value(parser *p, unsigned depth)
{
    unsigned char c;
    size_t idx;
    skip_ws(p);
    if (p->pos >= p->len) {
        fail(p, "unexpected end of input: a value expected");
        return MMG_JSON_NONE;
    }
    c = p->s[p->pos];
    if (c == '{' || c == '[')
        return parse_container(p, depth, c == '{');
    if (c == '"') {
        size_t off, n;
        idx = new_node(p, MMG_JSON_STRING);
        if (idx == MMG_JSON_NONE || parse_string(p, &off, &n))
            return MMG_JSON_NONE;
        p->d->nodes[idx].str = off;
        p->d->nodes[idx].str_len = n;
        return idx;
    }
    if (c == '-' || is_digit(c))
        return parse_number(p);
    if (c == 't' || c == 'f' || c == 'n') {
        int val = c == 't';
        mmg_json_type t = c == 'n' ? MMG_JSON_NULL : MMG_JSON_BOOL;
        idx = new_node(p, t);
        if (idx == MMG_JSON_NONE)
            return idx;
        if (!literal(p, c == 't' ? "true" : c == 'f' ? "false" : "null")) {
            fail(p, "unknown literal (true, false or null expected)");
            return MMG_JSON_NONE;
        }
        p->d->nodes[idx].boolean = val;
        return idx;
    }
    if (c >= 0x20 && c < 0x7F)
        fail(p, "unexpected character '%c'", (char)c);
    else
        fail(p, "unexpected byte 0x%02x", c);
    return MMG_JSON_NONE;
}

int mmg_json_parse(mmg_json_doc *doc, const char *text, size_t len, char *err, size_t errcap)
{
    parser p;
    size_t top;
    if (err && errcap)
        err[0] = '\0';
    if (!doc) {
        if (err && errcap)
            snprintf(err, errcap, "no document");
        return -1;
    }
    memset(doc, 0, sizeof(*doc));
    memset(&p, 0, sizeof(p));
    p.s = (const unsigned char *)text;
    p.len = text ? len : 0;
    p.line = 1;
    p.d = doc;
    p.err = err;
    p.errcap = errcap;
    if (p.len > MMG_JSON_MAX_TEXT) {
        fail(&p, "input larger than %lu bytes", (unsigned long)MMG_JSON_MAX_TEXT);
        return -1;
    }
    /* decoded strings are never longer than their encoding, and each needs
     * its two quotes in the input for one NUL here: len + 1 bytes suffice */
    doc->scap = p.len + 1;
    doc->strings = malloc(doc->scap);
    if (!doc->strings) {
        fail(&p, "out of memory");
        memset(doc, 0, sizeof(*doc));
        return -1;
    }
    if (p.len >= 3 && p.s[0] == 0xEF && p.s[1] == 0xBB && p.s[2] == 0xBF)
        p.pos = p.line_start = 3;
    skip_ws(&p);
    if (p.pos >= p.len) {
        fail(&p, "empty input: a JSON value expected");
        mmg_json_free(doc);
        return -1;
    }
    top = parse_value(&p, 0);
    if (top != MMG_JSON_NONE) {
        skip_ws(&p);
        if (p.pos < p.len)
            fail(&p, "unexpected text after the JSON value");
    }
    if (p.failed || top != 0) {
        if (!p.failed)
            fail(&p, "internal error");
        mmg_json_free(doc);
        return -1;
    }
    doc->text = text;
    doc->len = p.len;
    return 0;
}

void mmg_json_free(mmg_json_doc *doc)
{
    if (!doc)
        return;
    free(doc->nodes);
    free(doc->strings);
    memset(doc, 0, sizeof(*doc));
}

const mmg_json_node *mmg_json_node_at(const mmg_json_doc *doc, size_t i)
{
    if (!doc || i >= doc->n)
        return NULL;
    return &doc->nodes[i];
}

size_t mmg_json_member(const mmg_json_doc *doc, size_t obj, const char *key)
{
    const mmg_json_node *o = mmg_json_node_at(doc, obj);
    size_t c;
    if (!o || o->type != MMG_JSON_OBJECT || !key)
        return MMG_JSON_NONE;
    for (c = o->child; c != MMG_JSON_NONE && c < doc->n; c = doc->nodes[c].next)
        if (strcmp(doc->strings + doc->nodes[c].key, key) == 0)
            return c;
    return MMG_JSON_NONE;
}

const char *mmg_json_key(const mmg_json_doc *doc, size_t i)
{
    const mmg_json_node *nd = mmg_json_node_at(doc, i);
    return nd && nd->has_key && nd->key < doc->slen ? doc->strings + nd->key : "";
}

const char *mmg_json_string(const mmg_json_doc *doc, size_t i)
{
    const mmg_json_node *nd = mmg_json_node_at(doc, i);
    return nd && nd->type == MMG_JSON_STRING && nd->str < doc->slen ? doc->strings + nd->str : "";
}

const char *mmg_json_type_name(mmg_json_type t)
{
    switch (t) {
    case MMG_JSON_NULL: return "null";
    case MMG_JSON_BOOL: return "a boolean";
    case MMG_JSON_NUMBER: return "a number";
    case MMG_JSON_STRING: return "a string";
    case MMG_JSON_ARRAY: return "an array";
    case MMG_JSON_OBJECT: return "an object";
    }
    return "?";
}

void mmg_json_write_string(FILE *f, const char *s)
{
    const unsigned char *u = (const unsigned char *)(s ? s : "");
    fputc('"', f);
    for (; *u; u++) {
        switch (*u) {
        case '"': fputs("\\\"", f); break;
        case '\\': fputs("\\\\", f); break;
        case '\n': fputs("\\n", f); break;
        case '\r': fputs("\\r", f); break;
        case '\t': fputs("\\t", f); break;
        default:
            if (*u < 0x20)
                fprintf(f, "\\u%04x", *u);
            else
                fputc(*u, f);
        }
    }
    fputc('"', f);
}

void mmg_json_write_number(FILE *f, double x)
{
    if (!isfinite(x))
        fputs("null", f);
    else if (x == 0.0)
        fputs(signbit(x) ? "-0.0" : "0", f); /* keep the sign: it is what was simulated */
    else
        fprintf(f, "%.17g", x);
}

int mmg_json_fail(const mmg_json_doc *doc, size_t i, char *err, size_t cap, const char *what, const char *fmt, ...)
{
    char msg[384];
    const mmg_json_node *nd = mmg_json_node_at(doc, i);
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof(msg), fmt, ap);
    va_end(ap);
    if (err && cap) {
        if (nd)
            snprintf(err, cap, "%s%sline %u: %s", what ? what : "", what ? " " : "", nd->line, msg);
        else
            snprintf(err, cap, "%s%s%s", what ? what : "", what ? ": " : "", msg);
    }
    return -1;
}

int mmg_json_get_number(const mmg_json_doc *doc, size_t i, const char *what, const char *name, double *out,
                        char *err, size_t cap)
{
    const mmg_json_node *nd = mmg_json_node_at(doc, i);
    if (!nd || nd->type != MMG_JSON_NUMBER)
        return mmg_json_fail(doc, i, err, cap, what, "\"%s\" must be a number", name);
    *out = nd->number;
    return 0;
}
