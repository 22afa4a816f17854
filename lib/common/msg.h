/* A bounded message builder for human-readable reasons (config errors).
 * The runtime may not call stdio (it runs on bare-metal targets), so this
 * formats strings, integers and doubles itself. Always NUL-terminates and
 * silently truncates at the capacity. */
#ifndef MMG_COMMON_MSG_H
#define MMG_COMMON_MSG_H

#include <stddef.h>

typedef struct mmg_msg {
    char *buf;
    size_t cap, len;
} mmg_msg;

void mmg_msg_init(mmg_msg *m, char *buf, size_t cap);
void mmg_msg_str(mmg_msg *m, const char *s);
void mmg_msg_int(mmg_msg *m, long v);
/* 9 significant digits: fixed notation for 1e-4 <= |x| < 1e9, else d.ddde±XX */
void mmg_msg_dbl(mmg_msg *m, double x);

#endif
