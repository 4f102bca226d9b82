-- Runs 0.5 s (some CSV rows written), then a callback raises: the outputs
-- must be closed and left as *.incomplete, never under their final names.
local f16 = require "f16damage"
return f16.scenario {
  name = "fails_late", until_s = 2,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:when(function(s) return s.t >= 0.5 end, function() error("late failure") end)
    return sim
  end,
}
