-- ELEVATOR_JAM_PITCH_UP: both stabilator halves jam at +10 degrees at 5 s
-- (positive stab is trailing edge down in the Stevens & Lewis convention,
-- so the aircraft pitches nose down hard).
local f16 = require "f16damage"
local X = f16.expect

return f16.scenario {
  name = "preset ELEVATOR_JAM_PITCH_UP",
  until_s = 8,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:preset "ELEVATOR_JAM_PITCH_UP"
    return sim
  end,
  record = { "fcs/stab-left-eff-rad" },
  expect = {
    X.bit_identical_until("healthy until 5 s", 5),
    X.within("jammed at 0.1745 rad", 5.01, 8, { "fcs/stab-left-eff-rad", "==", 0.1745 }),
    X.eventually("strong pitch rate", { "velocities/q-rad_sec", "abs>", 0.3 }, 5, 8),
  },
}
