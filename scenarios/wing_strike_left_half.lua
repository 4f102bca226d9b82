-- WING_STRIKE_LEFT_HALF: left tip lost and the left mid section half lost
-- at 10 s: a larger asymmetry than the tip alone, so a faster roll-off.
local f16 = require "f16damage"
local X = f16.expect

return f16.scenario {
  name = "preset WING_STRIKE_LEFT_HALF",
  until_s = 16,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:preset "WING_STRIKE_LEFT_HALF"
    return sim
  end,
  record = { "damage/section/left_tip/loss", "damage/section/left_mid/loss" },
  expect = {
    X.bit_identical_until("healthy until 10 s", 10),
    X.at("both sections damaged", 10, function(s)
      return s["damage/section/left_tip/loss"] == 1 and s["damage/section/left_mid/loss"] == 0.5
    end),
    X.summary("two events at 10 s", function(sum) return #sum.events == 2 end),
    X.eventually("rolls past 30 degrees within 4 s", { "attitude/phi-rad", "abs>", 0.52 }, 10, 14),
  },
}
