-- Parameterised: the left stabilator's efficiency steps to mu at t (set
-- with --set mu=0.3 --set t=5). The stab now gives only part of the trim
-- moment, so the aircraft pitches down, and the split halves roll it.
local f16 = require "f16damage"
local X = f16.expect
local mu, t = f16.param("mu", 0.3), f16.param("t", 5)

return f16.scenario {
  name = ("stab efficiency step mu=%g at %g s"):format(mu, t),
  until_s = t + 10,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:preset("stab_efficiency_step", { t = t, mu = mu, surface = "stab_left" })
    return sim
  end,
  record = { "fcs/stab-left-eff-rad", "fcs/stab-left-cmd-rad" },
  expect = {
    X.bit_identical_until("healthy until the step", t),
    X.at("effective = mu x command", t + 0.5, function(s)
      return math.abs(s["fcs/stab-left-eff-rad"] - mu * s["fcs/stab-left-cmd-rad"]) < 1e-12
    end),
    X.eventually("pitches down", { "velocities/q-rad_sec", "<", -0.05 }, t, t + 10),
  },
}
