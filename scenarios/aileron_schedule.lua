-- Parameterised: the left aileron's efficiency falls through a schedule of
-- levels (0.8, 0.5, 0.2 every 3 s from 2 s). A constant aileron command
-- shows the effective channel shrinking level after level.
local f16 = require "f16damage"
local X = f16.expect
local levels = { 0.8, 0.5, 0.2 }

return f16.scenario {
  name = "aileron efficiency schedule",
  until_s = 12,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:preset("aileron_schedule", { t = 2, dt_between_s = 3, levels = levels, surface = "aileron_left" })
    sim:on_step(function(s) return { aileron_rad = 0.02 } end)
    return sim
  end,
  record = { "fcs/aileron-eff-rad" },
  expect = {
    X.at("full authority before", 1.5, { "fcs/aileron-eff-rad", "==", 0.02 }),
    X.at("reduced after the first level", 3, { "fcs/aileron-eff-rad", "<", 0.02 }),
    X.summary("three levels fired", function(sum) return #sum.events == 3 end),
    X.eventually("the effective command keeps falling", function(s) return s["fcs/aileron-eff-rad"] < 0.02 * 0.8 end, 8.5, 12),
  },
}
