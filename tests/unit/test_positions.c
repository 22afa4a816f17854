/* The azimuth fit over positions with exact rate inputs (no noise model
 * involved): single position branches, 2 positions, 0°/180°, ≥ 3 with a
 * bias, tilt, and the limits of the position table. */
#include <string.h>

#include "estim/positions.h"
#include "model/geometry.h"
#include "testutil.h"

static const double LAT = 55.79 * DEG;

static void add(mmg_positions *p, double psi, double beta, double roll, double pitch, double bias,
                double sd)
{
    double rate = mmg_earth_rate_y(psi, beta, LAT, roll, pitch) + bias;
    assert_int_equal(mmg_positions_add(p, beta, roll, pitch, rate, sd * sd, 1000), 0);
}

/* One position: ψ = asin(−Φ̇y/ω_N) − β on the |ψ + β| <= π/2 branch, the
 * other solution π − ψ − 2β reported as alternative, σ = σ_rate/(ω_N cos(ψ+β)). */
static void single_position(void **st)
{
    static const double psis[] = {-80, -30, 0, 12, 45, 89};
    static const double betas[] = {0, 30, -60};
    size_t i, j;
    (void)st;
    for (i = 0; i < 6; i++)
        for (j = 0; j < 3; j++) {
            mmg_positions p;
            mmg_pos_fit f;
            double psi = psis[i] * DEG, beta = betas[j] * DEG, wn = WE * cos(LAT);
            if (fabs(psi + beta) > 89.9 * DEG)
                continue;
            mmg_positions_clear(&p);
            add(&p, psi, beta, 0, 0, 0, 1e-8);
            assert_int_equal(mmg_positions_fit(&p, LAT, &f), 0);
            assert_true(f.flags & MMG_FLAG_AMBIGUOUS);
            CHECK_CLOSE(angle_diff(f.psi, psi), 0.0, 1e-9);
            CHECK_CLOSE(angle_diff(f.psi_alt, PI - psi - 2 * beta), 0.0, 1e-7);
            CHECK_CLOSE(f.sigma, 1e-8 / (wn * cos(psi + beta)), 1e-6 * f.sigma);
            assert_int_equal(f.distinct, 1);
        }
}

/* A rate beyond the horizontal Earth rate: clamped to ±90°, flagged. */
static void out_of_range(void **st)
{
    mmg_positions p;
    mmg_pos_fit f;
    (void)st;
    mmg_positions_clear(&p);
    assert_int_equal(mmg_positions_add(&p, 0, 0, 0, -1.2 * WE * cos(LAT), 1e-14, 10), 0);
    assert_int_equal(mmg_positions_fit(&p, LAT, &f), 0);
    assert_true(f.flags & MMG_FLAG_OUT_OF_RANGE);
    CHECK_CLOSE(angle_diff(f.psi, PI / 2), 0.0, 1e-9);
    assert_true(isfinite(f.sigma));
}

/* Four positions with a bias, level and tilted: exact ψ and bias; the fit
 * does not use the latitude on a level base (checked with a wrong one). */
static void four_positions(void **st)
{
    static const double b[4] = {0, 90, 180, 270};
    int tilt, k;
    (void)st;
    for (tilt = 0; tilt < 2; tilt++) {
        mmg_positions p;
        mmg_pos_fit f;
        double psi = 137 * DEG, bias = 0.5 * WE;
        mmg_positions_clear(&p);
        for (k = 0; k < 4; k++)
            add(&p, psi, b[k] * DEG, tilt ? 0.03 * k : 0, tilt ? -0.02 : 0, bias, 1e-8);
        assert_int_equal(mmg_positions_fit(&p, LAT, &f), 0);
        assert_false(f.flags & MMG_FLAG_AMBIGUOUS);
        assert_true(f.flags & MMG_FLAG_BIAS_ESTIMATED);
        assert_int_equal(!!(f.flags & MMG_FLAG_TILT), tilt);
        CHECK_CLOSE(angle_diff(f.psi, psi), 0.0, 1e-9);
        CHECK_CLOSE(f.bias, bias, 1e-15);
        assert_int_equal(f.distinct, 4);
        if (!tilt) {
            assert_int_equal(mmg_positions_fit(&p, 10 * DEG, &f), 0);
            CHECK_CLOSE(angle_diff(f.psi, psi), 0.0, 1e-9);
        }
    }
}

/* Two positions 90° apart: atan2 without bias; 0°/180°: the bias cancels
 * in the half difference, ambiguous. */
static void two_positions(void **st)
{
    mmg_positions p;
    mmg_pos_fit f;
    (void)st;
    mmg_positions_clear(&p);
    add(&p, 200 * DEG, 0, 0, 0, 0, 1e-8);
    add(&p, 200 * DEG, PI / 2, 0, 0, 0, 1e-8);
    assert_int_equal(mmg_positions_fit(&p, LAT, &f), 0);
    assert_false(f.flags & (MMG_FLAG_AMBIGUOUS | MMG_FLAG_BIAS_ESTIMATED));
    CHECK_CLOSE(angle_diff(f.psi, 200 * DEG), 0.0, 1e-9);
    mmg_positions_clear(&p);
    add(&p, 20 * DEG, 0, 0, 0, 0.4 * WE, 1e-8);
    add(&p, 20 * DEG, PI, 0, 0, 0.4 * WE, 1e-8);
    assert_int_equal(mmg_positions_fit(&p, LAT, &f), 0);
    assert_true(f.flags & MMG_FLAG_AMBIGUOUS);
    assert_true(f.flags & MMG_FLAG_BIAS_ESTIMATED);
    CHECK_CLOSE(angle_diff(f.psi, 20 * DEG), 0.0, 1e-9);
    CHECK_CLOSE(f.bias, 0.4 * WE, 1e-15);
}

/* Revisits merge by inverse variance; the table holds MMG_MAX_POSITIONS;
 * no data → no fit. */
static void records(void **st)
{
    mmg_positions p;
    mmg_pos_fit f;
    int k;
    (void)st;
    mmg_positions_clear(&p);
    assert_int_equal(mmg_positions_fit(&p, LAT, &f), -1);
    assert_int_equal(mmg_positions_add(&p, 0.1, 0, 0, 1.0, 1.0, 5), 0);
    assert_int_equal(mmg_positions_add(&p, 0.1 + 2 * PI, 0, 0, 4.0, 2.0, 5), 0); /* same angle */
    assert_int_equal(p.count, 1);
    CHECK_CLOSE(p.rec[0].wr / p.rec[0].w, (1.0 / 1.0 + 4.0 / 2.0) / (1.0 + 0.5), 1e-15);
    for (k = 1; k < MMG_MAX_POSITIONS; k++)
        assert_int_equal(mmg_positions_add(&p, 0.1 + 0.2 * k, 0, 0, 0.0, 1.0, 1), 0);
    assert_int_equal(mmg_positions_add(&p, 3.0, 0, 0, 0.0, 1.0, 1), -1);
    assert_false(mmg_positions_room_for(&p, 3.0, 0, 0, 0, 0, 0, 0));
    assert_true(mmg_positions_room_for(&p, 0.1, 0, 0, 0, 0, 0, 0));
    /* a non-finite or infinite-variance estimate carries no information */
    mmg_positions_clear(&p);
    assert_int_equal(mmg_positions_add(&p, 0.0, 0, 0, (double)NAN, 1.0, 1), 0);
    assert_int_equal(mmg_positions_add(&p, 0.0, 0, 0, 1.0, HUGE_VAL, 1), 0);
    assert_int_equal(p.count, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(single_position), cmocka_unit_test(out_of_range),
        cmocka_unit_test(four_positions),  cmocka_unit_test(two_positions),
        cmocka_unit_test(records),
    };
    return cmocka_run_group_tests_name("positions", tests, NULL, NULL);
}
