-- test_names.lua — one name per quantity, and misspelt names that say how
-- to fix them. A state key (phi_rad) and its property path
-- (attitude/phi-rad) are the same quantity everywhere: one column in a
-- log, either name in an expectation and in a row. A misspelt section,
-- preset, surface, failure mode, operator or property lists the valid
-- names and suggests the nearest (f16d_nearest_name; distances counted in
-- tests/unit/test_names.c); an expectation's bad property is reported at
-- the line of the expectation, with its name.
local f16 = require "f16damage"
local H = require "t_helper"
local X = f16.expect

-- one column for both names
local sim = H.trimmed()
sim:preset "WING_STRIKE_LEFT_TIP"
local log = {}
sim:run { until_s = 11, every = 10, log = log, properties = { "phi_rad", "attitude/phi-rad", "p_rps" } }
local cols = 0
for k, v in pairs(log) do if type(v) == "table" then cols = cols + 1 end end
H.eq(cols, 3, "time, phi and p: one column each")
H.ok(log["attitude/phi-rad"] and log.phi_rad == nil, "the column has the canonical path")
H.ok(log["velocities/p-rad_sec"], "p_rps recorded as its path")

-- expectations and rows take either name
local function strike()
  local s = f16.sim {}
  s:trim { altitude_m = 3000, airspeed_mps = 150 }
  s:preset "WING_STRIKE_LEFT_TIP"
  return s
end
local results, summary = f16.run_scenario(f16.scenario {
  name = "names", until_s = 12, every = 5, record = { "psi_rad", "attitude/psi-rad", "propulsion/thrust-N" },
  setup = strike,
  expect = {
    X.eventually("rolls (state key)", { "phi_rad", "abs>", 0.05 }, 10, 12),
    X.eventually("rolls (path)", { "attitude/phi-rad", "abs>", 0.05 }, 10, 12),
    X.always("row reads both", function(s) return s.phi_rad == s["attitude/phi-rad"] and s.t == s["sim/time-sec"] end),
  },
})
for _, r in ipairs(results) do H.eq(r.passed, true, r.name .. ": " .. r.message) end
H.eq(results[1].message, results[2].message, "the same quantity")
H.ok(summary.max["attitude/phi-rad"] and summary.max.phi_rad == nil, "summary keyed by the path")
H.eq(summary.scenario, "names", "the summary names the scenario")

-- a row read of a quantity not recorded says how to record it, and then works
local unrecorded = function(qbar_name, record)
  return f16.run_scenario(f16.scenario {
    name = "unrecorded", until_s = 0.1, record = record, setup = strike,
    expect = { X.final("qbar", function(s) return s[qbar_name] > 0 end) },
  })
end
H.raises(unrecorded, "property 'aero/qbar-Pa' is not recorded: add it to the scenario's record list (record = { \"aero/qbar-Pa\" })",
         "aero/qbar-Pa")
H.eq(unrecorded("aero/qbar-Pa", { "aero/qbar-Pa" })[1].passed, true, "recorded, it reads")
H.raises(unrecorded, "unknown property 'aero/qbar-pa' (did you mean 'aero/qbar-Pa'?)", "aero/qbar-pa")

-- misspelt names: the valid names and the nearest
local s = H.trimmed()
H.raises(s.schedule, "unknown section 'left_wingtip' (sections: left_root, left_mid, left_tip,", s, 1,
         f16.section_loss { section = "left_wingtip" })
H.raises(s.schedule, "did you mean 'left_tip'?)", s, 1, f16.section_loss { section = "left_wingtip" })
H.raises(s.preset, "unknown preset 'WING_STRIKE_LEFT' (presets: WING_STRIKE_LEFT_TIP,", s, "WING_STRIKE_LEFT")
H.raises(s.preset, "did you mean 'WING_STRIKE_LEFT_TIP'?)", s, "WING_STRIKE_LEFT")
H.raises(s.preset, "rudder_loss; did you mean 'rudder_loss'?", s, "ruder_loss")
H.raises(s.schedule, "unknown surface 'aileron_lft' (surfaces: stab_left, stab_right, aileron_left, aileron_right, rudder; did you mean 'aileron_left'?)",
         s, 1, f16.control_failure { surface = "aileron_lft", mode = "lost" })
H.raises(f16.control_failure, "unknown failure mode 'jammed' (modes: healthy, jam, efficiency_loss, lost, free_floating; did you mean 'jam'?)",
         { surface = "rudder", mode = "jammed" })
H.raises(s.control_logic, "did you mean 'rudder'?", s, "ruder", function(_, u) return u end)
H.raises(s.get, "unknown property 'aero/alpha_rad' (did you mean 'aero/alpha-rad'? sim:properties() lists them)", s, "aero/alpha_rad")
H.raises(s.random_profile, "random profile: unknown section 'left_tpi' (sections: left_root,", s, { sections = { "left_tpi" } })
H.raises(s.random_profile, "did you mean 'left_tip'?", s, { sections = { "left_tpi" } })
H.raises(s.random_profile, "unknown modes entry 'lose' (modes: healthy, jam, efficiency_loss, lost, free_floating; did you mean 'lost'?)",
         s, { modes = { "lose" } })
H.eq(#s:profile(), 0, "nothing was scheduled")

-- an event time given as a string is refused, naming the event and the value
H.raises(f16.section_loss, "section_loss: field 't': number expected, got the string '10'", { section = "left_tip", t = "10" })
H.raises(f16.engine_failure, "engine_failure: field 'thrust_factor': number expected, got the string '0.5'", { thrust_factor = "0.5" })

-- an expectation's operator at its line; its property at its line, with its name
local err = H.raises(X.at, "unknown operator '=>' (operators: <, <=, >, >=, ==, ~=, abs<, abs<=, abs>, abs>=; did you mean '>='?)",
                     "n", 1, { "p_rps", "=>", 1 })
local typo = X.eventually("it rolls", { "attitude/phi-rda", "abs>", 0.2 }) local typo_line = 84
err = H.raises(f16.run_scenario, "expectation 'it rolls': unknown property 'attitude/phi-rda' (did you mean 'attitude/phi-rad'? sim:properties() lists them)",
               f16.scenario { name = "typo", until_s = 1, setup = strike, expect = { typo } })
H.ok(err:find("test_names.lua:" .. typo_line .. ": expectation 'it rolls'", 1, true), err)
H.ok(not err:find("f16damage/scenario.lua", 1, true), "not blamed on the library: " .. err)
print("names: ok")
