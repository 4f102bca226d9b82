-- A conditional trigger: the engine fails when the altitude drops below a
-- threshold (--set floor_m=2950). The aircraft is trimmed in a shallow
-- descent, so the trigger fires part-way through; the event then enters
-- the damage manager's window like a scheduled one.
local f16 = require "f16damage"
local X = f16.expect
local floor_m = f16.param("floor_m", 2950)

return f16.scenario {
  name = ("engine fails below %g m"):format(floor_m),
  until_s = 40,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150, gamma_rad = -0.02 }
    sim:when(function(s) return s.altitude_m < floor_m end,
             f16.engine_failure { hard = true, label = "engine fails below the floor" })
    return sim
  end,
  record = { "propulsion/thrust-N" },
  expect = {
    X.summary("fired once", function(sum)
      return #sum.events == 1, ("%d events"):format(#sum.events)
    end),
    X.always("thrust only while above the floor", function(s)
      return s["position/h-m"] >= floor_m - 1 or s["propulsion/thrust-N"] == 0
    end),
    X.final("engine out at the end", { "propulsion/thrust-N", "==", 0 }),
  },
}
