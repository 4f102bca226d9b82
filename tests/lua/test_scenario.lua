-- The scenario runner and every expectation kind, passing and failing.
local f16 = require "f16damage"
local H = require "t_helper"
local X = f16.expect

local scn = f16.scenario {
  name = "runner test",
  until_s = 14,
  setup = function(ctx)
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:preset "WING_STRIKE_LEFT_TIP"
    return sim
  end,
  expect = {
    X.at("level before the strike", 9, { "velocities/p-rad_sec", "abs<", 1e-9 }),
    X.within("wings level before the strike", 0, 9.99, { "attitude/phi-rad", "abs<", 1e-9 }),
    X.eventually("rolls after", { "velocities/p-rad_sec", "abs>", 0.1 }, 10, 14),
    X.always("airspeed sane", function(s) return s["velocities/vt-mps"] > 100 end),
    X.final("ends rolled", { "attitude/phi-rad", "abs>", 0.3 }),
    X.summary("one event at 10 s", function(sum) return #sum.events == 1 and math.abs(sum.events[1].t_s - 10) < 1e-9 end),
    X.bit_identical_until("healthy until the strike", 10),
    X.at("this one fails", 12, { "velocities/p-rad_sec", "abs<", 1e-9 }),
    X.always("always fails at the strike", { "velocities/p-rad_sec", "abs<", 1e-9 }),
    X.eventually("never", { "velocities/p-rad_sec", ">", 100 }, 0, 1),
  },
}
local res = f16.run_scenario(scn)
H.eq(#res, 10, "ten results")
for i = 1, 7 do H.ok(res[i].passed, res[i].name .. ": " .. res[i].message) end
H.ok(not res[8].passed, "failing expectation reported")
H.ok(res[8].message:find("want abs<", 1, true), res[8].message)
-- the message of a {path, op, value} predicate is built only for the row reported
H.ok(not res[9].passed and res[9].message:find("^fails at t=10%.%d+ s: velocities/p%-rad_sec = .* %(want abs< 1e%-09%)$"), res[9].message)
H.ok(not res[10].passed and res[10].message:find("^never held; last: velocities/p%-rad_sec = .* %(want > 100%)$"), res[10].message)

-- A check that raises is a fault of the scenario, not a failed expectation:
-- the run raises (the CLI exits 3), naming the expectation and the error.
local unrecorded = f16.scenario {
  name = "unrecorded", until_s = 0.1,
  setup = function() local sim = f16.sim {} sim:trim { altitude_m = 3000, airspeed_mps = 150 } return sim end,
  expect = { X.at("unrecorded path", 0, function(s) return s["forces/fbx-N"] > 0 end) },
}
local err = H.raises(f16.run_scenario, "expectation 'unrecorded path' raised an error: ", unrecorded)
H.ok(err:find("is not recorded", 1, true), err)
local boom = f16.scenario {
  name = "boom", until_s = 0.1,
  setup = function() local sim = f16.sim {} sim:trim { altitude_m = 3000, airspeed_mps = 150 } return sim end,
  expect = { { name = "boom", check = function() error("check exploded") end } },
}
err = H.raises(f16.run_scenario, "check exploded", boom)
H.ok(err:find("test_scenario.lua:%d+: check exploded"), err)

H.raises(f16.scenario, "'setup'", { name = "x" })
H.raises(f16.scenario, "unknown field 'expekt'", { name = "x", setup = print, expekt = {} })
H.raises(f16.scenario, "expect[1] is not an expectation", { name = "x", setup = print, expect = { 5 } })
H.raises(X.at, "predicate must be a function", "n", 1, 42)
H.raises(X.at, "unknown operator '<<' (operators: <, <=, >, >=, ==, ~=, abs<, abs<=, abs>, abs>=; did you mean '<='?)",
         "n", 1, { "p", "<<", 1 })
local bad = f16.scenario { name = "bad setup", setup = function() return 1 end }
err = H.raises(f16.run_scenario, "scenario 'bad setup': setup must return a sim", bad)
H.ok(err:find("test_scenario.lua:%d+: scenario 'bad setup'"), err)
-- Streaming: the healthy reference of bit_identical_until is stepped only
-- to the sample interval containing t (not to until_s), and its failure is
-- reported as the healthy reference run's.
local made, ref_steps = 0, 0
local function lockstep(fail_ref)
  made = 0
  return f16.scenario {
    name = "lockstep", until_s = 3,
    setup = function()
      made = made + 1
      local is_ref = made == 2
      local sim = f16.sim {}
      sim:trim { altitude_m = 3000, airspeed_mps = 150 }
      sim:schedule(0.5, f16.section_loss { section = "left_tip" })
      sim:on_step(function(s)
        if is_ref then
          ref_steps = ref_steps + 1
          if fail_ref and s.t > 0.2 then error("reference boom") end
        end
      end)
      return sim
    end,
    expect = { X.bit_identical_until("until 0.5", 0.5), X.final("ran", { "sim/time-sec", ">", 2.9 }) },
  }
end
res = f16.run_scenario(lockstep(false))
H.ok(res[1].passed and res[2].passed, res[1].message)
H.eq(made, 2, "one reference")
H.ok(ref_steps >= 50 and ref_steps <= 52, "reference stepped to 0.5 s only: " .. ref_steps)
err = H.raises(f16.run_scenario, "expectation 'until 0.5' raised an error: the healthy reference run failed: ", lockstep(true))
H.ok(err:find("reference boom", 1, true), err)
print("test_scenario ok")
