-- Monte-Carlo over the seeded random profile generator: eight random
-- damage profiles (seeds 100..107), 10 s each; the statistic of the lowest
-- altitude is reproducible run to run, and every profile is valid.
local f16 = require "f16damage"
local X = f16.expect

local function mc()
  return f16.random.montecarlo {
    n = 8, seed = 100, until_s = 10, every = 50,
    spec = { t_min_s = 1, t_max_s = 5, events_min = 1, events_max = 3 },
    setup = function()
      local sim = f16.sim {}
      sim:trim { altitude_m = 3000, airspeed_mps = 150 }
      return sim
    end,
    measure = function(sim, summary) return summary.min["position/h-m"] end,
  }
end

return f16.scenario {
  name = "Monte-Carlo over random profiles",
  until_s = 1,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    return sim
  end,
  expect = {
    X.summary("reproducible statistics", function()
      local a, b = mc(), mc()
      for i = 1, a.n do
        if a.values[i] ~= b.values[i] then return false, "run " .. i .. " differs" end
      end
      return true, ("min altitude mean %.1f m, std %.1f m over %d runs"):format(a.mean, a.std, a.n)
    end),
    X.summary("every run had 1..3 events", function()
      for _, p in ipairs(mc().profiles) do
        if #p < 1 or #p > 3 then return false, #p .. " events" end
      end
      return true
    end),
  },
}
