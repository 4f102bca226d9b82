-- Suite fixture (in a subdirectory, for recursive discovery): a left wing
-- tip loss at t = 0.5 s (fraction: --set fraction=F) rolls the aircraft.
local f16 = require "f16damage"
local expect = f16.expect
return f16.scenario {
  name = "pass_damage",
  until_s = 1.5,
  setup = function(ctx)
    local sim = f16.sim { dt = 0.02 }
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:schedule(0.5, f16.section_loss { section = "left_tip", fraction = f16.param("fraction", 1) })
    return sim
  end,
  expect = {
    expect.summary("one event fired", function(s) return #s.events == 1, #s.events .. " events" end),
    expect.eventually("rolls (either way: the sign depends on the physics option)",
                      { "attitude/phi-rad", "abs>", 0.001 }),
  },
}
