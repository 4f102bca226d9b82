-- ELEVATOR_JAM_NEUTRAL: both stabilator halves jam at 0 rad at 5 s. The
-- trim needs a little negative stab, so the jammed aircraft pitches down.
local f16 = require "f16damage"
local X = f16.expect

return f16.scenario {
  name = "preset ELEVATOR_JAM_NEUTRAL",
  until_s = 12,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:preset "ELEVATOR_JAM_NEUTRAL"
    sim:on_step(function(s) return { elevator_rad = -0.05 } end) -- the pilot pulls: no effect
    return sim
  end,
  record = { "fcs/stab-left-eff-rad", "fcs/stab-right-eff-rad" },
  expect = {
    X.within("jammed at neutral whatever the command", 5.01, 12, function(s)
      return s["fcs/stab-left-eff-rad"] == 0 and s["fcs/stab-right-eff-rad"] == 0
    end),
    X.eventually("pitches down", { "velocities/q-rad_sec", "<", -0.01 }, 5, 12),
  },
}
