/* pyrun: start a Python test script so that, under `meson test
 * --wrap=valgrind`, the tools it runs are checked by valgrind but the
 * Python interpreter is not.
 *
 *     pyrun /usr/bin/python3 script.py args...
 *
 * Valgrind (without --trace-children) runs a program it exec()s natively:
 * this launcher is the valgrind-wrapped test, execs the interpreter, and
 * tells the script through MMG_TOOLS_WRAP to put the tools under valgrind
 * (valgrind's preload in LD_PRELOAD shows that we run under it). Python
 * under valgrind would only double the test time and check nothing of
 * ours. An MMG_TOOLS_WRAP already set is left alone. */
#define _POSIX_C_SOURCE 200809L /* setenv, execv */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int main(int argc, char **argv)
{
    const char *pre = getenv("LD_PRELOAD");
    if (argc < 2) {
        fprintf(stderr, "pyrun: usage: pyrun INTERPRETER SCRIPT [ARGS...]\n");
        return 2;
    }
    if (!getenv("MMG_TOOLS_WRAP") && pre && strstr(pre, "vgpreload"))
        setenv("MMG_TOOLS_WRAP",
               "valgrind --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect,possible "
               "--show-leak-kinds=definite,indirect,possible -q",
               1);
    execv(argv[1], argv + 1);
    fprintf(stderr, "pyrun: cannot run %s\n", argv[1]);
    return 127;
}
