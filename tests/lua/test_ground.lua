-- test_ground.lua — no hidden initial state, and the ground ends the flight.
-- A sim that was neither trimmed nor given a state refuses to step with a
-- message naming sim:trim and sim:set_state; set_state on it needs airspeed
-- and altitude. A dive from 20 m (theta - alpha = -0.3 rad at 150 m/s, about
-- -44 m/s vertically) reaches the ground within half a second: sim:run ends
-- there with a complete summary that says so (the crossing time lies in the
-- last step), sim:step raises, ground = "continue" flies on.
local f16 = require "f16damage"
local H = require "t_helper"

local fresh = f16.sim {}
H.raises(fresh.step, "the sim has no initial condition: call sim:trim{altitude_m =, airspeed_mps =} or sim:set_state{", fresh, 1)
H.raises(fresh.run, "the sim has no initial condition", fresh, { until_s = 1 })
H.eq(fresh.t, 0, "nothing stepped")
H.eq(fresh.state.airspeed_mps, 0, "no hidden airspeed") H.eq(fresh.controls.throttle, 0, "no hidden throttle")
H.raises(fresh.set_state, "give at least airspeed_mps and altitude_m", fresh, { phi_rad = 0.1 })
H.raises(fresh.set, "no initial condition", fresh, "attitude/phi-rad", 0.1)
fresh:set_state { airspeed_mps = 150, altitude_m = 3000 }
H.eq(fresh.state.alpha_rad, 0, "the fields not given are 0")
fresh:step(1)
H.near(fresh.t, 0.01, 1e-12, "steps once it has a state")

local function diving(opts)
  local sim = f16.sim(opts or {})
  sim:set_state { airspeed_mps = 150, altitude_m = 20, alpha_rad = 0.05, theta_rad = -0.25, power_pct = 20 }
  sim:set_controls { throttle = 0.3 }
  return sim
end

local sim = diving()
H.eq(sim:config().ground, "stop", "the default")
local sum = sim:run { until_s = 5 }
H.eq(sum.stop, "ground_impact", "the run says how it ended")
local g = sum.ground_impact
H.ok(g.t_s > sim.t - sim.dt and g.t_s <= sim.t, "the crossing lies in the last step")
H.ok(g.vertical_speed_mps < -30 and g.vertical_speed_mps > -60, "falling at about 44 m/s")
H.ok(sum.final["position/h-m"] <= 0, "the last row is the impact step")
H.eq(sum.steps, sim.steps, "steps counted to the impact")
H.raises(sim.step, "step: ground impact at t = ", sim, 1)

local on = diving { ground = "continue" }
local s2 = on:run { until_s = 1 }
H.eq(s2.stop, "end_time", "continue: to the end time")
H.ok(s2.min["position/h-m"] < -10, "below the ground")
H.eq(s2.ground_impact, nil, "no impact reported")
local set = diving()
set:set_ground "continue"
set:step(100)
H.raises(set.set_ground, "unknown value 'sometimes' (accepted: stop, continue)", set, "sometimes")
H.raises(f16.sim, "unknown value 'bounce'", { ground = "bounce" })

-- in a scenario: the run ends at the impact, complete, and expectations see it
local results, summary = f16.run_scenario(f16.scenario {
  name = "dive", until_s = 5,
  setup = function() return diving() end,
  expect = {
    f16.expect.summary("it hit the ground", function(s) return s.stop == "ground_impact" end),
    f16.expect.at("the run ended before", 4, { "position/h-m", ">", 0 }),
  },
})
H.eq(results[1].passed, true, "a summary expectation sees the impact")
H.eq(results[2].passed, false, "an expectation after the impact fails")
H.ok(results[2].message:find("the run ended before t=4", 1, true), results[2].message)
print("ground: ok")
