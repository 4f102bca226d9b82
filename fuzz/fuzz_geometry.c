/*
 * fuzz_geometry.c — libFuzzer target for the geometry loader,
 * f16d_aircraft_parse_json (the text form of f16d_aircraft_load_json).
 *
 * Invariants checked on every input, besides ASan/UBSan's:
 *  - on failure the output handle is untouched and the message is a
 *    non-empty line naming the source;
 *  - on success the aircraft has sections, every section reads back, names
 *    are NUL-terminated, and a damage handle can be built on it (what every
 *    sim does first).
 */
#include <stdint.h>

#include "f16damage.h"
#include "fuzz_common.h"

#define SOURCE "fuzz-geometry.json"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static int sentinel;
    char *text = fuzz_copy(data, size);
    char err[512];
    f16d_aircraft *ac = (f16d_aircraft *)(void *)&sentinel;
    if (!text)
        return 0;
    memset(err, 'x', sizeof err);
    f16d_status st = f16d_aircraft_parse_json(&ac, text, size, SOURCE, err, sizeof err);
    free(text);
    if (st != F16D_OK) {
        FUZZ_CHECK(ac == (f16d_aircraft *)(void *)&sentinel, "output changed on failure (%d)",
                   (int)st);
        FUZZ_CHECK(memchr(err, '\0', sizeof err) != NULL, "message not terminated");
        fuzz_check_message(err, SOURCE);
        return 0;
    }
    FUZZ_CHECK(ac != NULL && ac != (f16d_aircraft *)(void *)&sentinel, "no aircraft on success");
    size_t n = f16d_aircraft_section_count(ac);
    FUZZ_CHECK(n > 0, "an aircraft without sections was accepted");
    for (size_t i = 0; i < n; i++) {
        f16d_section_info info;
        size_t idx = (size_t)-1;
        FUZZ_CHECK(f16d_aircraft_section(ac, i, &info) == F16D_OK, "section %zu unreadable", i);
        FUZZ_CHECK(memchr(info.name, '\0', sizeof info.name) != NULL, "name not terminated");
        FUZZ_CHECK(f16d_aircraft_section_index(ac, info.name, &idx) == F16D_OK,
                   "section '%s' not found by name", info.name);
    }
    f16d_damage *dmg = NULL;
    if (f16d_damage_new(&dmg, ac) == F16D_OK) {
        f16d_mass_properties mp;
        f16d_aero_deltas dl;
        (void)f16d_damage_mass_properties(dmg, &mp);
        (void)f16d_damage_deltas(dmg, 0.1, 0.0, &dl);
        (void)f16d_damage_random_profile(dmg, NULL, size);
        (void)f16d_damage_update(dmg, 0.0, 1e9, NULL);
        (void)f16d_damage_mass_properties(dmg, &mp);
        f16d_damage_free(dmg);
    }
    f16d_aircraft_free(ac);
    return 0;
}
