-- The validity envelope from Lua: sim{envelope=...}, set_envelope,
-- get_envelope, warnings() and the run summary's warnings; policy warn
-- warns once per quantity, stop raises at the step that leaves it and
-- keeps the last state inside, ignore checks nothing.
local f16 = require "f16damage"
local H = require "t_helper"

local function pull_up(env)
  local sim = f16.sim { envelope = env }
  sim:trim { altitude_m = 3000, airspeed_mps = 150 }
  sim:on_step(function(s) if s.t >= 0.5 then return { elevator_rad = -0.3 } end end)
  return sim
end

-- warn (the default policy): once per quantity, however long it stays out
local sim = pull_up { alpha_max_rad = 0.1 }
local sum = sim:run { until_s = 2 }
H.eq(#sim:warnings(), 1, "one warning for alpha")
H.ok(sim:warnings()[1]:find("alpha", 1, true), sim:warnings()[1])
H.eq(#sum.warnings, 1, "the summary lists it")
H.eq(sum.warnings[1], sim:warnings()[1], "same line")
local env = sim:get_envelope()
H.eq(env.policy, "warn", "policy")
H.near(env.alpha_max_rad, 0.1, 0, "alpha_max_rad")
H.near(env.beta_max_rad, math.rad(30), 1e-12, "default beta limit")
H.eq(env.violations[1], "alpha_rad", "violations")
-- a second run reports only its own warnings
sum = sim:run { until_s = 2.5 }
H.eq(#sum.warnings, 0, "no new warning in the second run")
sim:close()

-- stop: raises at the step, the sim keeps the last state inside
sim = pull_up { policy = "stop", alpha_max_rad = 0.1 }
local err = H.raises(sim.run, "stopped (envelope policy 'stop')", sim, { until_s = 2 })
H.ok(err:find("t = 0.83 s: alpha", 1, true), err)
H.near(sim.t, 0.82, 1e-9, "time of the last state inside")
H.ok(sim.state.alpha_rad <= 0.1, "last state inside the envelope")
H.eq(#sim:warnings(), 0, "stop does not warn")
sim:close()

-- set_envelope keeps what it is not given; a policy string alone works
sim = pull_up { policy = "stop", alpha_max_rad = 0.1 }
sim:set_envelope { policy = "ignore" }
H.near(sim:get_envelope().alpha_max_rad, 0.1, 0, "limit kept")
sim:run { until_s = 2 }
H.eq(#sim:warnings(), 0, "ignore: no warning")
sim:set_envelope "warn"
H.eq(sim:get_envelope().policy, "warn", "policy string")
sim:close()

-- bad envelopes are errors before anything runs
H.raises(f16.sim, "envelope: unknown field 'alpha_max'", { envelope = { alpha_max = 1 } })
H.raises(f16.sim, "unknown policy 'sometimes' (accepted: warn, stop, ignore)", { envelope = { policy = "sometimes" } })
H.raises(f16.sim, "field 'beta_max_rad': number expected, got string", { envelope = { beta_max_rad = "30" } })
H.raises(f16.sim, "envelope: limits must be finite", { envelope = { alpha_min_rad = 1, alpha_max_rad = 0 } })

-- a scenario's envelope field
local res, s2 = f16.run_scenario(f16.scenario {
  name = "scenario envelope", until_s = 1, envelope = { policy = "warn", alpha_max_rad = 0.05 },
  setup = function() local sm = f16.sim {} sm:trim { altitude_m = 3000, airspeed_mps = 150 } return sm end,
})
H.eq(#res, 0, "no expectations")
H.ok(s2.warnings[1] and s2.warnings[1]:find("alpha", 1, true), "the scenario's envelope applies")
print("test_envelope ok")
