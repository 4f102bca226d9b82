local f16 = require "f16damage"
return f16.scenario {
  name = "set_state_nan", until_s = 1,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:set_state { alpha_rad = 0 / 0 }
    return sim
  end,
}
