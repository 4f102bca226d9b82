-- The same pull-up under the default "warn" policy: the run completes
-- (exit 0), the warning is printed once and recorded in the summary.
local f16 = require "f16damage"
return f16.scenario {
  name = "envelope_warn", until_s = 3,
  setup = function()
    local sim = f16.sim { envelope = { alpha_max_rad = 0.1 } }
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:on_step(function(s) if s.t >= 0.5 then return { elevator_rad = -0.3 } end end)
    return sim
  end,
}
