-- Parameterised: total rudder loss at t (--set t=3). The effective rudder
-- command is zero from then on, whatever is commanded.
local f16 = require "f16damage"
local X = f16.expect
local t = f16.param("t", 3)

return f16.scenario {
  name = ("rudder total loss at %g s"):format(t),
  until_s = t + 5,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:preset("rudder_loss", { t = t })
    sim:on_step(function() return { rudder_rad = 0.05 } end)
    return sim
  end,
  record = { "fcs/rudder-eff-rad" },
  expect = {
    X.at("rudder works before", t - 0.5, { "fcs/rudder-eff-rad", "==", 0.05 }),
    X.within("no rudder after", t + 0.01, t + 5, { "fcs/rudder-eff-rad", "==", 0 }),
    X.eventually("yaw before the loss", { "velocities/r-rad_sec", "abs>", 1e-4 }, 0, t),
  },
}
