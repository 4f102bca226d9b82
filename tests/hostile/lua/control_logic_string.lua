local f16 = require "f16damage"
return f16.scenario {
  name = "control_logic_string", until_s = 1,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:control_logic("rudder", function(t, u, s) return "left" end)
    return sim
  end,
}
