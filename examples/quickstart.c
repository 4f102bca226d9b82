/*
 * quickstart.c — the C API in twenty lines (docs/c-api.md shows it): trim
 * the built-in F-16, schedule a preset, run, read the state. Built and run
 * by ctest (tests/examples).
 */
#include <stdio.h>

#include <f16damage.h>

int main(void)
{
    f16d_sim *sim = NULL;
    if (f16d_sim_new(&sim, NULL) != F16D_OK) /* built-in F-16, RK4, dt 0.01 s */
        return 1;
    f16d_trim_request trim = {.altitude_m = 3000.0, .airspeed_mps = 150.0};
    f16d_trim_result res;
    if (f16d_sim_trim(sim, &trim, &res) != F16D_OK) { /* sets state and commands */
        fprintf(stderr, "trim: %s\n", f16d_sim_errmsg(sim));
        return 1;
    }
    f16d_damage_load_preset(f16d_sim_damage(sim), "WING_STRIKE_LEFT_TIP");
    if (f16d_sim_run_until(sim, 20.0) != F16D_OK) { /* events fire in their step */
        fprintf(stderr, "run: %s\n", f16d_sim_errmsg(sim));
        return 1;
    }
    f16d_state s;
    f16d_sim_get_state(sim, &s);
    printf("p = %.3f rad/s, phi = %.3f rad\n", s.p_rps, s.phi_rad);
    f16d_sim_free(sim);
    return 0;
}
