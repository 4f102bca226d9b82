-- Suite fixture: one expectation holds, one deliberately fails (the runner
-- must report it and exit 1).
local f16 = require "f16damage"
local expect = f16.expect
return f16.scenario {
  name = "fail_deliberate",
  until_s = 1,
  setup = function(ctx)
    local sim = f16.sim { dt = 0.02 }
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    return sim
  end,
  expect = {
    expect.final("airspeed positive", { "velocities/vt-mps", ">", 0 }),
    expect.final("deliberately impossible: airspeed above 1000 m/s",
                 { "velocities/vt-mps", ">", 1000 }),
  },
}
