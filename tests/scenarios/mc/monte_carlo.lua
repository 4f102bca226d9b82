-- Suite fixture: a seeded Monte-Carlo case. The random profile follows the
-- case seed (f16damage test --seed S --repeat K), so the results must be
-- identical across runs and across --jobs values.
local f16 = require "f16damage"
local expect = f16.expect
return f16.scenario {
  name = "monte_carlo",
  until_s = 1,
  setup = function(ctx)
    local sim = f16.sim { dt = 0.02 }
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:random_profile { t_min_s = 0.1, t_max_s = 0.8, events_min = 1, events_max = 3 }
    return sim
  end,
  expect = {
    expect.final("still flying", { "velocities/vt-mps", ">", 50 }),
    expect.summary("events recorded", function(s)
      local parts = {}
      for _, e in ipairs(s.events) do parts[#parts + 1] = ("%.6f %s"):format(e.t_s, e.change) end
      return true, table.concat(parts, "; ")
    end),
  },
}
