-- Suite fixture: healthy trimmed flight stays level; every expectation holds.
local f16 = require "f16damage"
local expect = f16.expect
return f16.scenario {
  name = "pass_level",
  until_s = 2,
  setup = function(ctx)
    local sim = f16.sim { dt = 0.02 }
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    return sim
  end,
  expect = {
    expect.always("altitude held", { "position/h-m", ">", 2990 }),
    expect.final("airspeed held", { "velocities/vt-mps", ">", 149 }),
  },
}
