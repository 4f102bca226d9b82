/*
 * test_damage_geometry.c — the section table: the built-in F-16 equals
 * data/f16_sections.json, the balance section is derived so the healthy
 * totals are the base plant, and every validation error names the source,
 * the section and the field.
 */
#include "damage_fixtures.h"

static const char *const NAMES[13] = {"left_root",    "left_mid",  "left_tip",     "right_root",
                                      "right_mid",    "right_tip", "stab_left",    "stab_right",
                                      "vtail",        "rudder",    "aileron_left", "aileron_right",
                                      "fuselage_main"};

static void builtin_equals_the_data_file(void **st)
{
    f16d_aircraft *a = NULL, *b = NULL;
    char err[512] = "";
    size_t i;
    (void)st;
    assert_int_equal(f16d_aircraft_new_default(&a), F16D_OK);
    assert_int_equal(
        f16d_aircraft_load_json(&b, F16D_SOURCE_DIR "/data/f16_sections.json", err, sizeof err),
        F16D_OK);
    assert_int_equal(f16d_aircraft_section_count(a), 13);
    assert_int_equal(f16d_aircraft_section_count(b), 13);
    for (i = 0; i < 13; i++) {
        f16d_section_info sa, sb;
        size_t idx;
        assert_int_equal(f16d_aircraft_section(a, i, &sa), F16D_OK);
        assert_int_equal(f16d_aircraft_section(b, i, &sb), F16D_OK);
        assert_memory_equal(&sa, &sb, sizeof sa);
        assert_string_equal(sa.name, NAMES[i]);
        assert_int_equal(f16d_aircraft_section_index(a, NAMES[i], &idx), F16D_OK);
        assert_int_equal(idx, i);
    }
    f16d_aircraft_free(a);
    f16d_aircraft_free(b);
}

static void table_rows_and_balance(void **st)
{
    f16d_aircraft *a = NULL;
    f16d_section_info s;
    size_t idx;
    (void)st;
    assert_int_equal(f16d_aircraft_new_default(&a), F16D_OK);
    assert_int_equal(f16d_aircraft_section(a, 2, &s), F16D_OK); /* left_tip row */
    assert_string_equal(s.type, "wing");
    assert_string_equal(s.side, "left");
    assert_true(s.area_m2 == 3.65 && s.chord_m == 1.8 && s.mass_kg == 100.0);
    assert_true(s.cg_m[1] == -4.3 && s.inertia_local_kgm2[2] == 500.0 &&
                s.cl_alpha_per_rad == 3.40);
    assert_int_equal(f16d_aircraft_section(a, 10, &s), F16D_OK);
    assert_string_equal(s.control, "aileron_left");
    assert_int_equal(f16d_aircraft_section(a, 12, &s), F16D_OK);
    assert_true(s.is_balance);
    /* m_b = M0 - (2 (280 + 180 + 100 + 90 + 18) + 110 + 25) = M0 - 1471 */
    assert_close(s.mass_kg, M0 - 1471.0, 1e-14);
    /* x_b = -sum m x / m_b = -(2 (140 + 36 - 10 - 405 - 3.6) - 462 - 120) / m_b */
    assert_close(s.cg_m[0],
                 -(2.0 * (140.0 + 36.0 - 10.0 - 405.0 - 3.6) - 462.0 - 120.0) / (M0 - 1471.0),
                 1e-12);
    assert_true(s.cg_m[1] == 0.0); /* mirrored sections cancel exactly */
    assert_true(s.inertia_local_kgm2[0] > 0.0 && s.inertia_local_kgm2[1] > 0.0);
    assert_int_equal(f16d_aircraft_section(a, 13, &s), F16D_E_INVALID_ARG);
    assert_int_equal(f16d_aircraft_section_index(a, "nose", &idx), F16D_E_UNKNOWN_NAME);
    f16d_aircraft_free(a);
}

/* A small valid geometry; tests break one thing at a time. */
static const char BASE_JSON[] = "{\"aircraft\": \"test\", \"sections\": [\n"
                                " {\"name\": \"w1\", \"type\": \"wing\", \"side\": \"left\", "
                                "\"area_m2\": 2.0, \"chord_m\": 1.0,\n"
                                "  \"mass_kg\": 50.0, \"cg_m\": [0.0, -1.0, 0.0], "
                                "\"inertia_local_kgm2\": {\"xx\": 1, \"yy\": 2, \"zz\": 3},\n"
                                "  \"cl_alpha_per_rad\": 1.0, \"cd0\": 0.01, \"x_arm_m\": 0.0},\n"
                                " {\"name\": \"w2\", \"type\": \"wing\", \"side\": \"right\", "
                                "\"area_m2\": 2.0, \"chord_m\": 1.0,\n"
                                "  \"mass_kg\": 50.0, \"cg_m\": [0.0, 1.0, 0.0], "
                                "\"inertia_local_kgm2\": {\"xx\": 1, \"yy\": 2, \"zz\": 3},\n"
                                "  \"cl_alpha_per_rad\": 1.0, \"cd0\": 0.01, \"x_arm_m\": 0.0, "
                                "\"control\": \"aileron_right\"}]}";

/* BASE_JSON with the first occurrence of `from` replaced by `to`. */
static f16d_status parse_variant(const char *from, const char *to, char *err, size_t n)
{
    char buf[4096];
    const char *p = strstr(BASE_JSON, from);
    f16d_aircraft *a = NULL;
    f16d_status st;
    assert_non_null(p);
    snprintf(buf, sizeof buf, "%.*s%s%s", (int)(p - BASE_JSON), BASE_JSON, to, p + strlen(from));
    st = f16d_aircraft_parse_json(&a, buf, strlen(buf), "geom.json", err, n);
    if (st == F16D_OK)
        f16d_aircraft_free(a);
    else
        assert_null(a);
    return st;
}

static void expect_error(const char *from, const char *to, const char *a, const char *b)
{
    char err[512] = "";
    assert_int_not_equal(parse_variant(from, to, err, sizeof err), F16D_OK);
    print_message("    %s\n", err);
    assert_non_null(strstr(err, "geom.json"));
    assert_non_null(strstr(err, a));
    if (b != NULL)
        assert_non_null(strstr(err, b));
}

static void any_aircraft_without_base(void **st)
{
    char err[512] = "";
    f16d_aircraft *a = NULL;
    f16d_damage *d = NULL;
    f16d_mass_properties mp;
    (void)st;
    assert_int_equal(
        f16d_aircraft_parse_json(&a, BASE_JSON, sizeof BASE_JSON - 1, "geom.json", err, sizeof err),
        F16D_OK);
    assert_int_equal(f16d_damage_new(&d, a), F16D_OK);
    assert_int_equal(f16d_damage_mass_properties(d, &mp), F16D_OK);
    /* No base block: the sections are the aircraft. Jxx = 2 (1 + 50 * 1^2) */
    assert_close(mp.mass_kg, 100.0, 1e-15);
    assert_close(mp.inertia_kgm2[0], 102.0, 1e-14);
    f16d_damage_free(d);
    f16d_aircraft_free(a);
}

static void validation_errors_name_section_and_field(void **st)
{
    (void)st;
    expect_error("\"area_m2\": 2.0, ", "", "section 'w1'", "'area_m2' is missing");
    expect_error("\"area_m2\": 2.0", "\"area_m2\": \"big\"", "'area_m2'", "expected a number");
    expect_error("\"mass_kg\": 50.0", "\"mass_kg\": 1e999", "'mass_kg'", "not a finite");
    expect_error("\"mass_kg\": 50.0", "\"mass_kg\": NaN", ":3:", "syntax error");
    expect_error("\"mass_kg\": 50.0", "\"mass_kg\": -5", "'mass_kg'", "negative");
    expect_error("\"area_m2\": 2.0", "\"area_m2\": -2.0", "'area_m2'", "negative");
    expect_error("\"name\": \"w2\"", "\"name\": \"w1\"", "duplicate", "'w1'");
    /* semantic errors carry the line:column of the section's object: w2
     * opens on line 5, column 2 of BASE_JSON */
    expect_error("\"side\": \"right\", \"area_m2\": 2.0", "\"side\": \"right\", \"area_m2\": -2.0",
                 "geom.json:5:2: section 'w2'", "negative");
    expect_error("\"type\": \"wing\"", "\"type\": \"winglet\"", "unknown type 'winglet'", NULL);
    expect_error("\"side\": \"left\"", "\"side\": \"top\"", "unknown side 'top'", NULL);
    expect_error("\"aileron_right\"", "\"flap\"", "unknown surface 'flap'", "section 'w2'");
    expect_error("\"area_m2\"", "\"aera_m2\"", "unknown field 'aera_m2'", NULL);
    expect_error("\"cg_m\": [0.0, -1.0, 0.0]", "\"cg_m\": [0.0, -1.0]", "'cg_m'", "3 numbers");
    expect_error("{\"xx\": 1, \"yy\": 2, \"zz\": 3}", "{\"xx\": 1, \"yy\": 2, \"zz\": 30}",
                 "inertia_local_kgm2", "triangle");
    expect_error("\"cg_m\": [0.0, -1.0, 0.0]", "\"cg_m\": [0.0, 1.0, 0.0]", "'cg_m'", "wrong side");
}

static void unphysical_balance_is_rejected(void **st)
{
    static const char bal[] =
        "\"control\": \"aileron_right\"}, {\"name\": \"body\", \"type\": "
        "\"fuselage\", \"side\": \"center\", \"area_m2\": 0, \"chord_m\": 0, "
        "\"balance\": true, \"cl_alpha_per_rad\": 0, \"cd0\": 0, \"x_arm_m\": 0}";
    char buf[4096], err[512] = "";
    f16d_aircraft *a = NULL;
    const char *base_ok = "{\"base\": {\"mass_kg\": 1000, \"inertia_kgm2\": {\"xx\": 500, \"yy\": "
                          "900, \"zz\": 1300}},";
    const char *base_light = "{\"base\": {\"mass_kg\": 80, \"inertia_kgm2\": {\"xx\": 500, \"yy\": "
                             "900, \"zz\": 1300}},";
    /* Physical base, but the wings alone already need Jxx = 2 (1 + 50 * 1^2) = 102 > 90:
     * the balance's local Ixx = 90 - 102 < 0. */
    const char *base_flat = "{\"base\": {\"mass_kg\": 1000, \"inertia_kgm2\": {\"xx\": 90, \"yy\": "
                            "900, \"zz\": 950}},";
    const char *p = strstr(BASE_JSON, "\"control\": \"aileron_right\"}");
    const char *bases[3] = {base_ok, base_light, base_flat};
    int i;
    (void)st;
    for (i = 0; i < 3; i++) {
        snprintf(buf, sizeof buf, "%s%.*s%s%s", bases[i], (int)(p - BASE_JSON - 1), BASE_JSON + 1,
                 bal, p + strlen("\"control\": \"aileron_right\"}"));
        err[0] = '\0';
        a = NULL;
        if (i == 0) {
            assert_int_equal(
                f16d_aircraft_parse_json(&a, buf, strlen(buf), "geom.json", err, sizeof err),
                F16D_OK);
            f16d_aircraft_free(a);
            continue;
        }
        assert_int_equal(
            f16d_aircraft_parse_json(&a, buf, strlen(buf), "geom.json", err, sizeof err),
            F16D_E_PARSE);
        print_message("    %s\n", err);
        assert_non_null(strstr(err, "section 'body'"));
        assert_non_null(strstr(err, "unphysical balance"));
        assert_null(a);
    }
    /* The balance section may not carry its own mass. */
    expect_error("\"mass_kg\": 50.0, \"cg_m\": [0.0, -1.0, 0.0]",
                 "\"balance\": true, \"mass_kg\": 50.0, \"cg_m\": [0.0, -1.0, 0.0]", "balance",
                 NULL);
}

static void unreadable_file(void **st)
{
    char err[512] = "";
    f16d_aircraft *a = NULL;
    (void)st;
    assert_int_equal(f16d_aircraft_load_json(&a, "no/such/file.json", err, sizeof err), F16D_E_IO);
    assert_non_null(strstr(err, "no/such/file.json"));
    assert_null(a);
    assert_int_equal(f16d_aircraft_parse_json(NULL, "{}", 2, "x", err, sizeof err),
                     F16D_E_INVALID_ARG);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(builtin_equals_the_data_file),
        cmocka_unit_test(table_rows_and_balance),
        cmocka_unit_test(any_aircraft_without_base),
        cmocka_unit_test(validation_errors_name_section_and_field),
        cmocka_unit_test(unphysical_balance_is_rejected),
        cmocka_unit_test(unreadable_file),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
