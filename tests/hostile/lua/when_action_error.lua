local f16 = require "f16damage"
return f16.scenario {
  name = "when_action_error", until_s = 1,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:when(function(s) return s.t >= 0.1 end, function(s) error("action exploded") end)
    return sim
  end,
}
