-- ENGINE_FLAMEOUT: hard engine failure at 5 s; thrust goes to zero and the
-- aircraft slows down.
local f16 = require "f16damage"
local X = f16.expect

return f16.scenario {
  name = "preset ENGINE_FLAMEOUT",
  until_s = 30,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:preset "ENGINE_FLAMEOUT"
    return sim
  end,
  record = { "propulsion/thrust-N", "damage/engine/hard-failure" },
  expect = {
    X.bit_identical_until("healthy until 5 s", 5),
    X.within("no thrust after the flameout", 5.01, 30, { "propulsion/thrust-N", "==", 0 }),
    X.at("thrust before", 4, { "propulsion/thrust-N", ">", 5000 }),
    X.final("slower", { "velocities/vt-mps", "<", 125 }),
    X.final("hard failure flagged", { "damage/engine/hard-failure", "==", 1 }),
  },
}
