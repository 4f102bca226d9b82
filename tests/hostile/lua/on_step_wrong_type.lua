local f16 = require "f16damage"
return f16.scenario {
  name = "on_step_wrong_type", until_s = 1,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:on_step(function(s) return "full aft stick" end)
    return sim
  end,
}
