/*
 * fuzz_snapshot.c — libFuzzer target for the damage-state restore,
 * f16d_damage_restore_json, on a handle for the built-in aircraft that is
 * already damaged (a preset profile applied).
 *
 * Invariants:
 *  - a failed restore leaves the state exactly as it was (the snapshot
 *    text before and after are equal) and sets a message naming the source;
 *  - an accepted snapshot round-trips: snapshot -> restore -> snapshot
 *    gives the same text.
 */
#include <stdint.h>

#include "f16damage.h"
#include "fuzz_common.h"

#define SOURCE "fuzz-snapshot.json"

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
    char *before = NULL, *after = NULL, *again = NULL;
    if (f16d_damage_new(&d, aircraft()) != F16D_OK)
        return 0;
    if (f16d_preset_count() > 1)
        (void)f16d_damage_load_preset(d, f16d_preset_name(1));
    (void)f16d_damage_update(d, 0.0, 1e6, NULL);
    FUZZ_CHECK(f16d_damage_snapshot_json(d, &before) == F16D_OK, "snapshot failed");

    char *text = fuzz_copy(data, size);
    if (!text)
        goto out;
    f16d_status st = f16d_damage_restore_json(d, text, size, SOURCE);
    free(text);
    FUZZ_CHECK(f16d_damage_snapshot_json(d, &after) == F16D_OK, "snapshot failed");
    if (st != F16D_OK) {
        FUZZ_CHECK(strcmp(before, after) == 0, "failed restore changed the state:\n%s\n---\n%s",
                   before, after);
        fuzz_check_message(f16d_damage_errmsg(d), SOURCE);
        goto out;
    }
    FUZZ_CHECK(f16d_damage_restore_json(d, after, strlen(after), "roundtrip") == F16D_OK,
               "own snapshot rejected: %s\n%s", f16d_damage_errmsg(d), after);
    FUZZ_CHECK(f16d_damage_snapshot_json(d, &again) == F16D_OK, "snapshot failed");
    FUZZ_CHECK(strcmp(after, again) == 0, "round trip differs:\n%s\n---\n%s", after, again);
    {
        f16d_mass_properties mp;
        f16d_aero_deltas dl;
        (void)f16d_damage_mass_properties(d, &mp);
        (void)f16d_damage_deltas(d, 0.2, 0.05, &dl);
    }
out:
    f16d_free(before);
    f16d_free(after);
    f16d_free(again);
    f16d_damage_free(d);
    return 0;
}
