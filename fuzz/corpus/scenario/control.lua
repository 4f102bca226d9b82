{section = "left_mid", surface = "rudder", mode = "jam", position_rad = 0.05, efficiency = 0.5, t = 0.01}
