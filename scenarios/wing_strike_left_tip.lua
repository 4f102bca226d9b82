-- WING_STRIKE_LEFT_TIP: total loss of the left wing tip at 10 s. Checks the
-- mass and area bookkeeping and the roll that the asymmetry produces.
local f16 = require "f16damage"
local X = f16.expect

return f16.scenario {
  name = "preset WING_STRIKE_LEFT_TIP",
  until_s = 20,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:preset "WING_STRIKE_LEFT_TIP"
    return sim
  end,
  record = { "damage/section/left_tip/loss", "inertia/mass-kg", "metrics/sections-Sw-m2", "inertia/cg-y-m" },
  expect = {
    X.bit_identical_until("healthy until 10 s", 10),
    X.at("tip gone", 10, { "damage/section/left_tip/loss", "==", 1 }),
    X.at("lighter", 10, { "inertia/mass-kg", "<", 9295 }),
    X.at("less wing area", 10, function(s) return s["metrics/sections-Sw-m2"] < 27.87 end),
    X.at("CG off the centre line", 10, { "inertia/cg-y-m", "abs>", 0.01 }),
    X.eventually("rolls off", { "attitude/phi-rad", "abs>", 0.5 }, 10, 20),
  },
}
