/*
 * test_names.c — f16d_nearest_name and the hint of an unknown name
 * (common/names.c). The distances are counted by hand: "=>" is one swap of
 * adjacent characters from ">="; "left_wingtip" is 4 deletions from
 * "left_tip" (12 characters: a third is 4, near); "gama" is one insertion
 * from "gamma", the stem of "gamma_rad"; "x" is 1 edit from every
 * one-letter name but no shorter than it, so nothing is offered; of
 * equally near names the one closest in length, then the first.
 */
#include "test_util.h"

#include <string.h>

#include "common/names.h"
#include "f16damage.h"

static const char *const ops[] = {
    "<", "<=", ">", ">=", "==", "~=", "abs<", "abs<=", "abs>", "abs>="};
static const char *const sections[] = {"left_root", "left_mid",  "left_tip",  "right_root",
                                       "right_mid", "right_tip", "stab_left", "stab_right"};
static const char *const options[] = {"altitude_m",    "airspeed_mps", "gamma_rad",
                                      "turn_rate_rps", "free_bank",    "split_stab"};

static void nearest_should_count_swaps_and_stems(void **state)
{
    (void)state;
    assert_string_equal(f16d_nearest_name("=>", ops, 10), ">=");
    assert_string_equal(f16d_nearest_name("=<", ops, 10), "<=");
    assert_string_equal(f16d_nearest_name("abs=>", ops, 10), "abs>=");
    assert_string_equal(f16d_nearest_name("left_wingtip", sections, 8), "left_tip");
    assert_string_equal(f16d_nearest_name("LEFT_TIP", sections, 8), "left_tip"); /* case */
    assert_string_equal(f16d_nearest_name("stab_rigth", sections, 8), "stab_right");
    assert_string_equal(f16d_nearest_name("gama", options, 6), "gamma_rad");
    assert_string_equal(f16d_nearest_name("airspeed", options, 6), "airspeed_mps");
    static const char *const modes[] = {"healthy", "jam", "efficiency_loss", "lost"};
    assert_string_equal(f16d_nearest_name("jammed", modes, 4), "jam"); /* 3 edits, a prefix */
    static const char *const fields[] = {"name", "setup", "until_s", "every", "record"};
    assert_string_equal(f16d_nearest_name("untill_s", fields, 5), "until_s");
}

static void nearest_should_stay_silent_when_nothing_is_near(void **state)
{
    (void)state;
    static const char *const one[] = {"a", "b"};
    assert_null(f16d_nearest_name("x", one, 2));
    assert_null(f16d_nearest_name("fuselage", sections, 8));
    assert_null(f16d_nearest_name(NULL, sections, 8));
    assert_null(f16d_nearest_name("left_tip", NULL, 0));
    /* the name itself is never its own suggestion */
    assert_null(f16d_nearest_name("left_tip", (const char *const[]){"left_tip"}, 1));
}

static void hint_should_list_the_names_and_the_nearest(void **state)
{
    (void)state;
    char buf[300];
    f16di_names_hint(buf, sizeof buf, "operators", "=>", ops, 10);
    assert_string_equal(buf, "(operators: <, <=, >, >=, ==, ~=, abs<, abs<=, abs>, abs>=; "
                             "did you mean '>='?)");
    f16di_names_hint(buf, sizeof buf, "sections", "fuselage", sections, 3);
    assert_string_equal(buf, "(sections: left_root, left_mid, left_tip)");
    f16di_names_hint(buf, 12, "sections", "x", sections, 8); /* cut, still terminated */
    assert_int_equal(strlen(buf), 11);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(nearest_should_count_swaps_and_stems),
        cmocka_unit_test(nearest_should_stay_silent_when_nothing_is_near),
        cmocka_unit_test(hint_should_list_the_names_and_the_nearest),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
