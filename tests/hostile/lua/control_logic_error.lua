local f16 = require "f16damage"
return f16.scenario {
  name = "control_logic_error", until_s = 1,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:control_logic("aileron_left", function(t, u, s) error("logic exploded") end)
    return sim
  end,
}
