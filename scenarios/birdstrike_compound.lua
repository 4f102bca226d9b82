-- BIRDSTRIKE_COMPOUND: 20 % of the right mid wing and 70 % of the thrust
-- lost at 5 s: a mild roll and a descent.
local f16 = require "f16damage"
local X = f16.expect

return f16.scenario {
  name = "preset BIRDSTRIKE_COMPOUND",
  until_s = 30,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:preset "BIRDSTRIKE_COMPOUND"
    return sim
  end,
  record = { "damage/section/right_mid/loss", "damage/engine/thrust-factor", "propulsion/thrust-N", "propulsion/thrust-base-N" },
  expect = {
    X.bit_identical_until("healthy until 5 s", 5),
    X.at("wing and engine damaged", 5, function(s)
      return s["damage/section/right_mid/loss"] == 0.2 and s["damage/engine/thrust-factor"] == 0.3
    end),
    X.within("thrust is 30 % of the base", 5.01, 30, function(s)
      return math.abs(s["propulsion/thrust-N"] - 0.3 * s["propulsion/thrust-base-N"]) < 1e-6 * s["propulsion/thrust-base-N"]
    end),
    X.final("with 30 % thrust it cannot hold its height", { "position/h-m", "<", 2900 }),
    X.eventually("a small roll disturbance", { "velocities/p-rad_sec", "abs>", 0.005 }, 5, 30),
  },
}
