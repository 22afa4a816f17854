/* The simulator against GSL's rk8pd (gsl_odeiv2, abs = rel tolerance
 * 1e-12) on 10 s of eq. (7), default profile, heading 30°, quadrature
 * 10·ω_E: CPU time (median of >= 5 interleaved runs) and error against
 * Hill's steady state (lib/model/hill.c, phases in long double) over the
 * last second. GSL produces every sample with gsl_odeiv2_driver_apply; at
 * this tolerance its steps would be about as long as a sample anyway, so it
 * takes one rk8pd step (13 evaluations of the right-hand side) per sample.
 * Two starts: from rest (the transient has decayed by t = 9 s to e^{−(a−ε)·9}
 * = 7e-13 of its start) and on Hill's state at t = 0 (pure method error).
 * The comparison itself is mmg-bench's (tools/bench/sim_gsl.c); this is its
 * long form. Usage: sim_vs_gsl [runs] */
#include <stdio.h>
#include <stdlib.h>

#include "bench.h"

#define NS 1000000u /* 10 s */

int main(int argc, char **argv)
{
    int runs = argc > 1 ? atoi(argv[1]) : 5, start;
    mb_simgsl_case *c;
    if (runs < 1 || runs > 16)
        return 1;
    c = mb_simgsl_case_new();
    if (!c)
        return 1;
    printf("10 s of eq. (7), default profile, heading 30 deg, q = 10 w_E; %d runs each\n", runs);
    printf("%-12s %-9s %12s %12s %14s\n", "start", "method", "median s", "min s", "err vs Hill");
    for (start = 0; start < 2; start++) {
        mb_simgsl r;
        if (mb_simgsl_compare(c, NS, runs, start == 0, &r)) {
            mb_simgsl_case_free(c);
            return 1;
        }
        printf("%-12s %-9s %12.4f %12.4f %14.3e   (%ld rk8pd steps)\n", start ? "steady" : "from rest",
               "rk8pd", r.gsl_s, r.gsl_min_s, r.gsl_err, r.gsl_steps);
        printf("%-12s %-9s %12.4f %12.4f %14.3e\n", start ? "steady" : "from rest", "mmg_sim", r.sim_s,
               r.sim_min_s, r.sim_err);
        printf("%-12s ratio (GSL / simulator, medians): %.0f x\n", "", r.gsl_s / r.sim_s);
    }
    mb_simgsl_case_free(c);
    return 0;
}
