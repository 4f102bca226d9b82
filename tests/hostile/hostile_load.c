/*
 * hostile_load.c — loads one geometry, profile or damage-state file through
 * the C API the way a host program would, for the hostile-input corpus:
 *
 *   hostile_load geometry|profile|snapshot FILE
 *
 * Exit 0: accepted; 2: rejected, with the library's one-line message on
 * stderr ("hostile_load: <message>"); 70: a library contract broke (the
 * output or the previous profile/state changed on failure, an empty
 * message, a message not naming the file), with "INVARIANT" on stderr.
 * The profile and snapshot loads run on a handle that already holds a
 * profile and a damaged state, so "nothing half-loaded" is checked.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "f16damage.h"

#define EXIT_INVARIANT 70

static int invariant(const char *what, const char *detail)
{
    fprintf(stderr, "hostile_load: INVARIANT: %s%s%s\n", what, detail ? ": " : "",
            detail ? detail : "");
    return EXIT_INVARIANT;
}

static int rejected(const char *path, const char *msg)
{
    if (!msg || !*msg)
        return invariant("empty error message", NULL);
    fprintf(stderr, "hostile_load: %s\n", msg);
    if (!strstr(msg, path))
        return invariant("the message does not name the file", path);
    return 2;
}

/* Whole file, any size (the loader must refuse big texts itself). */
static char *slurp(const char *path, size_t *len)
{
    FILE *f = fopen(path, "rb");
    char *buf = NULL;
    size_t cap = 0, n = 0;
    if (!f)
        return NULL;
    for (;;) {
        if (n + 65536 > cap) {
            size_t nc = cap ? cap * 2 : 1 << 20;
            char *nb = realloc(buf, nc);
            if (!nb) {
                free(buf);
                fclose(f);
                return NULL;
            }
            buf = nb;
            cap = nc;
        }
        size_t got = fread(buf + n, 1, cap - n, f);
        n += got;
        if (got == 0)
            break;
    }
    fclose(f);
    *len = n;
    return buf;
}

static int load_geometry(const char *path)
{
    static int sentinel;
    f16d_aircraft *ac = (f16d_aircraft *)(void *)&sentinel;
    char err[1024] = "";
    f16d_status st = f16d_aircraft_load_json(&ac, path, err, sizeof err);
    if (st != F16D_OK) {
        if (ac != (f16d_aircraft *)(void *)&sentinel)
            return invariant("the output handle changed on failure", NULL);
        return rejected(path, err);
    }
    printf("geometry: %zu sections\n", f16d_aircraft_section_count(ac));
    f16d_aircraft_free(ac);
    return 0;
}

static f16d_damage *damaged_handle(void)
{
    f16d_aircraft *ac = NULL;
    f16d_damage *d = NULL;
    if (f16d_aircraft_new_default(&ac) != F16D_OK || f16d_damage_new(&d, ac) != F16D_OK ||
        f16d_damage_load_preset(d, "BIRDSTRIKE_COMPOUND") != F16D_OK ||
        f16d_damage_update(d, 0.0, 1e6, NULL) != F16D_OK) {
        fprintf(stderr, "hostile_load: setup failed\n");
        exit(EXIT_INVARIANT);
    }
    f16d_aircraft_free(ac);
    return d;
}

static int load_profile(const char *path)
{
    f16d_damage *d = damaged_handle();
    char *before = NULL, *after = NULL;
    size_t n = f16d_damage_profile_count(d);
    int rc = 0;
    f16d_damage_profile_json(d, &before);
    f16d_status st = f16d_damage_load_profile(d, path);
    if (st != F16D_OK) {
        f16d_damage_profile_json(d, &after);
        if (f16d_damage_profile_count(d) != n || !before || !after || strcmp(before, after))
            rc = invariant("a failed load changed the previous profile", NULL);
        else
            rc = rejected(path, f16d_damage_errmsg(d));
    } else {
        printf("profile: %zu events\n", f16d_damage_profile_count(d));
    }
    f16d_free(before);
    f16d_free(after);
    f16d_damage_free(d);
    return rc;
}

static int load_snapshot(const char *path)
{
    f16d_damage *d = damaged_handle();
    char *before = NULL, *after = NULL;
    size_t len = 0;
    int rc = 0;
    char *text = slurp(path, &len);
    if (!text) {
        fprintf(stderr, "hostile_load: %s: cannot read\n", path);
        f16d_damage_free(d);
        return 2;
    }
    f16d_damage_snapshot_json(d, &before);
    f16d_status st = f16d_damage_restore_json(d, text, len, path);
    free(text);
    f16d_damage_snapshot_json(d, &after);
    if (st != F16D_OK) {
        if (!before || !after || strcmp(before, after))
            rc = invariant("a failed restore changed the state", NULL);
        else
            rc = rejected(path, f16d_damage_errmsg(d));
    } else {
        printf("snapshot: restored\n");
    }
    f16d_free(before);
    f16d_free(after);
    f16d_damage_free(d);
    return rc;
}

int main(int argc, char **argv)
{
    if (argc != 3) {
        fprintf(stderr, "usage: hostile_load geometry|profile|snapshot FILE\n");
        return 2;
    }
    if (strcmp(argv[1], "geometry") == 0)
        return load_geometry(argv[2]);
    if (strcmp(argv[1], "profile") == 0)
        return load_profile(argv[2]);
    if (strcmp(argv[1], "snapshot") == 0)
        return load_snapshot(argv[2]);
    fprintf(stderr, "hostile_load: unknown kind '%s'\n", argv[1]);
    return 2;
}
