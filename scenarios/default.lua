-- default: the built-in scenario of the README quick start. A trimmed F-16
-- at 3000 m and 150 m/s loses its left wing tip at 10 s (preset
-- WING_STRIKE_LEFT_TIP); 30 s are flown with no pilot input.
local f16 = require "f16damage"
local X = f16.expect

return f16.scenario {
  name = "default: wing strike left tip at 3000 m, 150 m/s",
  until_s = 30,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:preset "WING_STRIKE_LEFT_TIP"
    return sim
  end,
  record = { "inertia/cg-y-m", "metrics/sections-Sw-m2" },
  expect = {
    X.bit_identical_until("healthy flight until the strike", 10),
    X.within("trimmed level flight before the strike", 0, 9.99, { "position/h-m", "abs<", 3000.001 }),
    X.at("the CG moves sideways after the tip loss", 10, { "inertia/cg-y-m", "abs>", 0.01 }),
    X.eventually("the asymmetric loss rolls the aircraft", { "velocities/p-rad_sec", "abs>", 0.2 }, 10, 15),
    X.final("uncontrolled, it loses height", { "position/h-m", "<", 2800 }),
  },
}
