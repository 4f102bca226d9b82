/*
 * fuzz_profile.c — libFuzzer target for the damage-profile loader,
 * f16d_damage_parse_profile, on a fresh damage handle for the built-in
 * aircraft that already holds a profile (the "rudder_loss" preset or
 * whatever the first preset is).
 *
 * Invariants:
 *  - a failed load leaves the previous profile exactly as it was (count and
 *    JSON text) and sets a message naming the source;
 *  - a successful load round-trips: profile -> JSON -> parse gives the same
 *    JSON text again;
 *  - the loaded profile can be run (update over a long window) without
 *    tripping a sanitizer.
 */
#include <stdint.h>

#include "f16damage.h"
#include "fuzz_common.h"

#define SOURCE "fuzz-profile.json"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static f16d_aircraft *aircraft(void)
{
    static f16d_aircraft *ac;
    if (!ac && f16d_aircraft_new_default(&ac) != F16D_OK)
        abort();
    return ac;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    f16d_damage *d = NULL;
    char *before = NULL, *after = NULL;
    if (f16d_damage_new(&d, aircraft()) != F16D_OK)
        return 0;
    if (f16d_preset_count() > 0)
        (void)f16d_damage_load_preset(d, f16d_preset_name(0));
    size_t n_before = f16d_damage_profile_count(d);
    FUZZ_CHECK(f16d_damage_profile_json(d, &before) == F16D_OK, "profile_json failed");

    char *text = fuzz_copy(data, size);
    if (!text)
        goto out;
    f16d_status st = f16d_damage_parse_profile(d, text, size, SOURCE);
    free(text);
    if (st != F16D_OK) {
        FUZZ_CHECK(f16d_damage_profile_count(d) == n_before,
                   "failed load changed the profile count %zu -> %zu", n_before,
                   f16d_damage_profile_count(d));
        FUZZ_CHECK(f16d_damage_profile_json(d, &after) == F16D_OK, "profile_json failed");
        FUZZ_CHECK(strcmp(before, after) == 0, "failed load changed the profile");
        fuzz_check_message(f16d_damage_errmsg(d), SOURCE);
        goto out;
    }
    /* Round trip of what was accepted. */
    FUZZ_CHECK(f16d_damage_profile_json(d, &after) == F16D_OK, "profile_json failed");
    {
        f16d_damage *d2 = NULL;
        char *again = NULL;
        if (f16d_damage_new(&d2, aircraft()) == F16D_OK) {
            FUZZ_CHECK(f16d_damage_parse_profile(d2, after, strlen(after), "roundtrip") == F16D_OK,
                       "own profile JSON rejected: %s\n%s", f16d_damage_errmsg(d2), after);
            FUZZ_CHECK(f16d_damage_profile_json(d2, &again) == F16D_OK, "profile_json failed");
            FUZZ_CHECK(strcmp(after, again) == 0, "round trip differs:\n%s\n---\n%s", after, again);
            f16d_free(again);
            f16d_damage_free(d2);
        }
    }
    (void)f16d_damage_update(d, 0.0, 1e6, NULL);
    {
        f16d_mass_properties mp;
        f16d_aero_deltas dl;
        double u[4] = {0.01, -0.01, 0.02, 0.0};
        (void)f16d_damage_mass_properties(d, &mp);
        (void)f16d_damage_deltas(d, 0.2, 0.05, &dl);
        (void)f16d_damage_map_controls(d, 1.0, u, 4, u);
    }
out:
    f16d_free(before);
    f16d_free(after);
    f16d_damage_free(d);
    return 0;
}
