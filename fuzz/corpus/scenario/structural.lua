{mass_delta_kg = -120, cg_shift_m = {0.1, -0.02, 0}, inertia_delta_kgm2 = {1, 2, 3, 0, 0, 0}, thrust_factor = 0.3, hard = true, t = 0}
