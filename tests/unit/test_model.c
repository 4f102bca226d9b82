/*
 * test_model.c — the base plant against the book's check case.
 *
 * Stevens, Lewis & Johnson, "Aircraft Control and Simulation", Table
 * 3.5-2: Vt 500 ft/s, alpha 0.5, beta -0.2, phi -1, theta 1, psi -1 rad,
 * P 0.7, Q -0.8, R 0.9 rad/s, pn 1000, pe 900, h 10000 ft, pow 90 %;
 * throttle 0.9, elevator +20 deg, aileron -15 deg, rudder -20 deg (surfaces
 * at those positions), xcg 0.40. Intermediate values from
 * shared REFERENCE-checkcase.md (computed with the book's tables).
 */
#include "test_util.h"

#include <string.h>

#include "model/aero_tables.h"
#include "model/atmosphere.h"
#include "model/engine.h"
#include "model/plant.h"
#include "model/units.h"

static void check_case(double *x, double *u)
{
    const double d2r = F16D_RAD_PER_DEG;
    double xc[X_COUNT] = {500.0, 0.5,        -0.2,       -1.0,        1.0,        -1.0,
                          0.7,   -0.8,       0.9,        1000.0,      900.0,      10000.0,
                          90.0,  20.0 * d2r, 20.0 * d2r, -15.0 * d2r, -20.0 * d2r};
    memcpy(x, xc, sizeof xc);
    u[U_THROTTLE] = 0.9;
    u[U_STAB_L] = u[U_STAB_R] = 20.0 * d2r;
    u[U_AIL] = -15.0 * d2r;
    u[U_RUD] = -20.0 * d2r;
}

/* Table lookups at the check-case point (REFERENCE-checkcase.md). */
static void tables_should_match_reference_intermediates(void **state)
{
    (void)state;
    const double a = 0.5 * F16D_DEG_PER_RAD, b = -0.2 * F16D_DEG_PER_RAD;
    /* the reference prints 7 decimals: agree to half a unit of the last one */
    const double h7 = 5e-8, h6 = 5e-7;
    assert_close_abs(f16di_cx(a, 20.0), 0.0574028, 0.0, h7);
    assert_close_abs(f16di_cy(b, -15.0, -20.0), 0.1560998, 0.0, h7);
    assert_close_abs(f16di_cz(a, b, 20.0), -1.9219779, 0.0, h7);
    assert_close_abs(f16di_cl(a, b), 0.0241163, 0.0, h7);
    assert_close_abs(f16di_cm(a, 20.0), -0.1120347, 0.0, h7);
    assert_close_abs(f16di_cn(a, b), -0.0066951, 0.0, h7);
    assert_close_abs(f16di_dlda(a, b), -0.0300270, 0.0, h7);
    assert_close_abs(f16di_dldr(a, b), 0.0001059, 0.0, h7);
    assert_close_abs(f16di_dnda(a, b), 0.0054656, 0.0, h7);
    assert_close_abs(f16di_dndr(a, b), -0.0289987, 0.0, h7);
    double d[9];
    f16di_damp(a, d);
    const double dref[9] = {1.648732,  0.561065,  0.543665,  -28.783662, 0.614287,
                            -0.247307, -6.145916, -0.591485, 0.135408};
    for (int i = 0; i < 9; i++) /* printed with 6 decimals */
        assert_close_abs(d[i], dref[i], 0.0, h6);
}

static void atmosphere_and_engine_should_match_reference(void **state)
{
    (void)state;
    f16d_air_data air;
    f16di_atmosphere(500.0, 10000.0, &air);
    assert_close(air.mach, 0.4643595, 1e-6);
    assert_close(air.qbar_psf, 219.724515, 1e-6);
    assert_close(f16di_tgear(0.9), 78.262, 1e-9);
    assert_close(f16di_thrust_lbf(90.0, 10000.0, air.mach), 15912.065, 1e-7);
    assert_close(f16di_pdot(90.0, f16di_tgear(0.9)), -58.690, 1e-9);
    /* the cell ports disagree on: Tidle(10 000 ft, M 0.6) = -710 lbf at idle power */
    assert_close(f16di_thrust_lbf(0.0, 10000.0, 0.6), -710.0, 1e-12);
}

/* The batched lookup gives exactly the single lookups, over a grid that
 * covers interpolation, breakpoints and extrapolation in every argument. */
static void batched_lookup_should_equal_single_lookups(void **state)
{
    (void)state;
    for (double a = -17.0; a <= 52.0; a += 2.3) {
        for (double b = -37.0; b <= 37.0; b += 3.7) {
            for (double e = -29.0; e <= 29.0; e += 7.25) {
                f16d_table_values v;
                f16di_aero_tables_eval(a, b, e, 0.5 * e, -e, &v);
                assert_true(v.cx == f16di_cx(a, e) && v.cm == f16di_cm(a, e));
                assert_true(v.cz == f16di_cz(a, b, e) && v.cy == f16di_cy(b, 0.5 * e, -e));
                assert_true(v.cl == f16di_cl(a, b) && v.cn == f16di_cn(a, b));
                assert_true(v.dlda == f16di_dlda(a, b) && v.dldr == f16di_dldr(a, b));
                assert_true(v.dnda == f16di_dnda(a, b) && v.dndr == f16di_dndr(a, b));
                double d[9];
                f16di_damp(a, d);
                assert_memory_equal(d, v.damp, sizeof d);
            }
        }
    }
}

/* Published derivatives (Table 3.5-2), book units. */
static void check_case_derivatives_should_match_the_book(void **state)
{
    (void)state;
    f16d_plant p;
    f16di_plant_init(&p, 0.40);
    double x[X_COUNT], u[U_COUNT], xd[X_COUNT];
    check_case(x, u);
    f16d_plant_out out;
    f16di_plant_rhs(&p, x, u, 1, xd, &out);
    const double book[13] = {-75.23724, -0.8813491, -0.4759990, 2.505734,  0.3250820,
                             2.145926,  12.62679,   0.9649671,  0.5809759, 342.4439,
                             -266.7707, 248.1241,   -58.690};
    for (int i = 0; i < 13; i++) {
        /* rates: 5e-4 (the book used rounded c1..c9, the exact tensor differs ~2e-4) */
        double tol = (i >= X_P && i <= X_R) ? 5e-4 : 1e-4;
        assert_close(xd[i], book[i], tol);
    }
    /* exact-tensor rates (REFERENCE-checkcase.md) */
    assert_close(xd[X_P], 12.62427, 2e-6);
    assert_close(xd[X_Q], 0.9649047, 2e-6);
    assert_close(xd[X_R], 0.5809157, 2e-6);
    /* totals after damping and transfer */
    assert_close(out.CX, 0.0424719, 5e-6);
    assert_close(out.CY, 0.1826655, 5e-6);
    assert_close(out.CZ, -1.6613130, 5e-6);
    /* actuators bypassed: no surface motion */
    for (int i = X_STAB_L; i < X_COUNT; i++)
        assert_true(xd[i] == 0.0);
}

/* The moment transfer about the CG equals the book's Cm/Cn correction. */
static void moments_should_include_the_xcg_transfer(void **state)
{
    (void)state;
    f16d_plant p;
    f16di_plant_init(&p, 0.40);
    double x[X_COUNT], u[U_COUNT], xd[X_COUNT];
    check_case(x, u);
    f16d_plant_out out;
    f16di_plant_rhs(&p, x, u, 1, xd, &out);
    const double qs = out.qbar_psf * 300.0;
    /* REFERENCE: ClT, CmT, CnT after damping and the xcg transfer */
    assert_close(out.M_ftlbf[0] / (qs * 30.0), 0.0579582, 5e-6);
    assert_close(out.M_ftlbf[1] / (qs * 11.32), 0.0266883, 5e-5);
    assert_close(out.M_ftlbf[2] / (qs * 30.0), -0.0011420, 5e-4);
}

/* Differential stab: positive (left - right) rolls right, and symmetric
 * deflection gives no roll from it (derivation in docs/physics.md). */
static void differential_stab_should_roll_right_for_left_down(void **state)
{
    (void)state;
    assert_close(f16di_cl_dstab_per_rad, 0.0730, 2e-3);
    f16d_plant p;
    f16di_plant_init(&p, 0.35);
    double x[X_COUNT] = {500.0, 0.05, 0.0,     0,    0.05, 0,     0, 0, 0,
                         0,     0,    10000.0, 50.0, 0.05, -0.05, 0, 0};
    double u[U_COUNT] = {0.5, 0.05, -0.05, 0, 0};
    double xd[X_COUNT];
    f16d_plant_out o1, o0;
    f16di_plant_rhs(&p, x, u, 1, xd, &o1);
    x[X_STAB_L] = x[X_STAB_R] = 0.0;
    f16di_plant_rhs(&p, x, u, 1, xd, &o0);
    assert_close(o1.Cl - o0.Cl, f16di_cl_dstab_per_rad * 0.05, 1e-12);
}

/* Actuator: rate limited, then first-order towards the clamped command. */
static void actuator_should_respect_rate_and_position_limits(void **state)
{
    (void)state;
    f16d_plant p;
    f16di_plant_init(&p, 0.35);
    double x[X_COUNT] = {500.0, 0.05, 0.0, 0, 0.05, 0, 0, 0, 0, 0, 0, 10000.0, 50.0, 0, 0, 0, 0};
    double u[U_COUNT] = {0.5, 1.0, 0.001, 1.0, -1.0};
    double xd[X_COUNT];
    f16di_plant_rhs(&p, x, u, 0, xd, NULL);
    assert_close(xd[X_STAB_L], 60.0 * F16D_RAD_PER_DEG, 1e-12); /* rate limit 60 deg/s */
    assert_close(xd[X_STAB_R], 20.2 * 0.001, 1e-12);            /* linear lag */
    assert_close(xd[X_AIL], 80.0 * F16D_RAD_PER_DEG, 1e-12);
    assert_close(xd[X_RUD], -120.0 * F16D_RAD_PER_DEG, 1e-12);
    x[X_STAB_L] = 24.9 * F16D_RAD_PER_DEG; /* near the 25 deg stop: lag to the limit */
    f16di_plant_rhs(&p, x, u, 0, xd, NULL);
    assert_close(xd[X_STAB_L], 20.2 * 0.1 * F16D_RAD_PER_DEG, 1e-9);
}

/* Healthy inertia: the exact tensor inverse reproduces the book's c1..c9 form. */
static void inverse_inertia_should_match_book_constants(void **state)
{
    (void)state;
    f16d_plant p;
    f16di_plant_init(&p, 0.35);
    const double gam = 9496.0 * 63100.0 - 982.0 * 982.0;
    assert_close(p.Jinv[0][0], 63100.0 / gam, 1e-14); /* c3 */
    assert_close(p.Jinv[0][2], 982.0 / gam, 1e-14);   /* c4 */
    assert_close(p.Jinv[2][2], 9496.0 / gam, 1e-14);  /* c9 */
    assert_close(p.Jinv[1][1], 1.0 / 55814.0, 1e-14); /* c7 */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(tables_should_match_reference_intermediates),
        cmocka_unit_test(atmosphere_and_engine_should_match_reference),
        cmocka_unit_test(batched_lookup_should_equal_single_lookups),
        cmocka_unit_test(check_case_derivatives_should_match_the_book),
        cmocka_unit_test(moments_should_include_the_xcg_transfer),
        cmocka_unit_test(differential_stab_should_roll_right_for_left_down),
        cmocka_unit_test(actuator_should_respect_rate_and_position_limits),
        cmocka_unit_test(inverse_inertia_should_match_book_constants),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
