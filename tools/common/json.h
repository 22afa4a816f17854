/* A small, dependency-free JSON (RFC 8259) reader and writer helpers for
 * the command-line tools' sidecars and model files.
 *
 * The parser builds a flat tree of nodes (index links, no pointers into
 * growing storage) so that it can be fuzzed: any byte string, of any length
 * up to MMG_JSON_MAX_TEXT, either parses or yields a one-line error with
 * the line and column; nothing else can happen (bounded depth, bounded
 * allocations, no recursion deeper than MMG_JSON_MAX_DEPTH).
 *
 * Strictness (all are errors): trailing commas, comments, leading zeros,
 * NaN/Infinity literals, numbers that overflow a double, control characters
 * and invalid UTF-8 in strings, lone surrogates, "\u0000" (strings are
 * NUL-terminated C strings), text after the top-level value. A UTF-8 byte
 * order mark at the start is skipped.
 *
 * Numbers are converted with strtod(): the tools never call setlocale(), so
 * the decimal point is '.'. Each number node also keeps its token (offset
 * and length in the input) so integers beyond 2^53 can be read exactly.
 */
#ifndef MMG_TOOLS_JSON_H
#define MMG_TOOLS_JSON_H

#include <stddef.h>
#include <stdio.h>

/** Largest input accepted, bytes (sidecars and model files are small). */
#define MMG_JSON_MAX_TEXT ((size_t)1 << 24)
/** Deepest nesting of arrays/objects accepted. */
#define MMG_JSON_MAX_DEPTH 64
/** Longest number token accepted, characters. */
#define MMG_JSON_MAX_NUMBER 128
/** "No node" (end of a sibling list, missing member). */
#define MMG_JSON_NONE ((size_t)-1)

typedef enum mmg_json_type {
    MMG_JSON_NULL,
    MMG_JSON_BOOL,
    MMG_JSON_NUMBER,
    MMG_JSON_STRING,
    MMG_JSON_ARRAY,
    MMG_JSON_OBJECT
} mmg_json_type;

typedef struct mmg_json_node {
    mmg_json_type type;
    int boolean;          /* BOOL: 0 or 1 */
    double number;        /* NUMBER: value (always finite) */
    size_t tok_off;       /* NUMBER: token offset in the input */
    size_t tok_len;       /* NUMBER: token length */
    size_t str;           /* STRING: offset of the decoded, NUL-terminated bytes in doc->strings */
    size_t str_len;       /* STRING: decoded length (no NUL inside) */
    size_t key;           /* object member: offset of its decoded key in doc->strings */
    int has_key;          /* 1 for an object member */
    size_t child;         /* ARRAY/OBJECT: first child, or MMG_JSON_NONE */
    size_t next;          /* next sibling, or MMG_JSON_NONE */
    size_t count;         /* ARRAY/OBJECT: number of children */
    unsigned line, col;   /* where the value (or its key) starts, 1-based */
} mmg_json_node;

typedef struct mmg_json_doc {
    mmg_json_node *nodes; /* nodes[0] is the top-level value */
    size_t n, cap;
    char *strings;        /* decoded strings and keys */
    size_t slen, scap;
    const char *text;     /* the input (not owned: keep it alive while using the doc) */
    size_t len;
} mmg_json_doc;

/* Parse text[0..len) (need not be NUL-terminated). On success returns 0 and
 * fills doc (free it with mmg_json_free()). On failure returns -1, leaves
 * doc empty (nothing to free, but mmg_json_free() is harmless) and writes a
 * one-line reason "line L, column C: ..." to err (may be NULL). */
int mmg_json_parse(mmg_json_doc *doc, const char *text, size_t len, char *err, size_t errcap);
void mmg_json_free(mmg_json_doc *doc);

/* Accessors; all accept MMG_JSON_NONE / out-of-range indices safely. */
const mmg_json_node *mmg_json_node_at(const mmg_json_doc *doc, size_t i);
/* The member of object `obj` named key, or MMG_JSON_NONE. */
size_t mmg_json_member(const mmg_json_doc *doc, size_t obj, const char *key);
const char *mmg_json_key(const mmg_json_doc *doc, size_t i);    /* "" if none */
const char *mmg_json_string(const mmg_json_doc *doc, size_t i); /* "" if not a string */
const char *mmg_json_type_name(mmg_json_type t);

/* Located one-line errors for the tools' file readers: writes
 * "<what> line L: <message>" (just "line L: ..." when what is NULL, and
 * "<what>: <message>" when i is no node) to err and returns -1. */
#if defined(__GNUC__)
__attribute__((format(printf, 6, 7)))
#endif
int mmg_json_fail(const mmg_json_doc *doc, size_t i, char *err, size_t cap, const char *what, const char *fmt, ...);
/* Node i as a number: 0 with *out, or mmg_json_fail(... "\"name\" must be a number"). */
int mmg_json_get_number(const mmg_json_doc *doc, size_t i, const char *what, const char *name, double *out,
                        char *err, size_t cap);

/* Writers (for sidecars): a JSON string literal with escapes, and a double
 * that reads back to the same bits ("%.17g"; non-finite values become null). */
void mmg_json_write_string(FILE *f, const char *s);
void mmg_json_write_number(FILE *f, double x);

#endif
