{type = 0/0, t = -1, section = ("x"):rep(100), fraction = 1e308, mode = {}, cg_shift_m = {0/0, 1/0, -1/0}, [1] = 1, [true] = false}
