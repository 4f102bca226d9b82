-- A long run (10000 s of flight: 2e5 steps at --dt 0.05, 1e6 at the default
-- dt) whose expectations are evaluated row by row: memory stays flat, so it
-- passes under a tight --memory-mb where keeping the history did not fit.
-- A SAS controller holds the aircraft after a stabilator efficiency step at
-- 1 s; the healthy reference of bit_identical_until is run only to 1 s.
local f16 = require "f16damage"
local X = f16.expect

return f16.scenario {
  name = "flat memory over a long run",
  until_s = 10000,
  setup = function()
    local sim = f16.sim {}
    local trim = sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:preset("stab_efficiency_step", { t = 1, mu = 0.8 })
    sim:on_step(f16.controllers.sas { trim = trim.controls })
    return sim
  end,
  expect = {
    X.bit_identical_until("healthy until the step", 1),
    X.at("level at 5000 s", 5000, { "attitude/phi-rad", "abs<", 0.01 }),
    X.within("wings level after the step", 2, 10000, { "attitude/phi-rad", "abs<", 0.01 }),
    X.always("height held", function(s) return math.abs(s["position/h-m"] - 3000) < 100 end),
    X.eventually("late sample", { "sim/time-sec", ">=", 9999 }),
    X.final("still flying at the end", { "velocities/vt-mps", ">", 100 }),
    X.summary("ran to the end", function(sum) return sum.t_end_s >= 10000 - 1e-6 end),
  },
}
