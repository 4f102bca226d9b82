local f16 = require "f16damage"
return f16.scenario {
  name = "on_step_error", until_s = 1,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:on_step(function(s) if s.t > 0.2 then error("on_step exploded") end end)
    return sim
  end,
}
