-- A hard pull-up past a lowered alpha limit under the "stop" policy: the run
-- stops at that step (exit 3) and the incomplete summary names the time,
-- the quantity and the last state inside the envelope.
local f16 = require "f16damage"
return f16.scenario {
  name = "envelope_stop", until_s = 3,
  setup = function()
    local sim = f16.sim { envelope = { policy = "stop", alpha_max_rad = 0.1 } }
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:on_step(function(s) if s.t >= 0.5 then return { elevator_rad = -0.3 } end end)
    return sim
  end,
}
