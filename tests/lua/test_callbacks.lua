-- when / on_step / on_event / control_logic, including error paths.
local f16 = require "f16damage"
local H = require "t_helper"

-- when: once, with an event, enters the same window rule as a scheduled
-- one: true at the boundary t = 0.5 s, it acts on the step (0.5, 0.51],
-- exactly like an event scheduled inside that window.
local a = H.trimmed()
local b = H.trimmed()
a:schedule(0.505, f16.engine_failure { thrust_factor = 0.5 })
b:when(function(s) return s.t >= 0.5 - 1e-12 end, f16.engine_failure { thrust_factor = 0.5 })
a:step(100) b:step(100)
H.eq(#b:events_fired(), 1, "trigger fired once")
H.eq(a:events_fired()[1].t, b:events_fired()[1].t, "same firing time as the scheduled event")
H.eq(a.state.airspeed_mps, b.state.airspeed_mps, "same trajectory")

-- persistent, continuous, delay
local sim = H.trimmed()
local n_once, n_pers, n_cont, t_delay = 0, 0, 0, nil
local flip = function(s) return math.floor(s.t * 10 + 1e-9) % 2 == 1 end -- true on odd tenths
sim:when(flip, function() n_once = n_once + 1 end)
sim:when(flip, function() n_pers = n_pers + 1 end, { persistent = true })
sim:when(flip, function() n_cont = n_cont + 1 end, { continuous = true })
sim:when(function(s) return s.t >= 0.2 end, function(s) t_delay = t_delay or s.t end, { delay = 0.3 })
sim:step(100) -- 1 s: five true episodes of 10 steps each
H.eq(n_once, 1, "once")
H.eq(n_pers, 5, "persistent re-arms")
H.eq(n_cont, 50, "continuous every step while true")
H.near(t_delay, 0.5, 1e-9, "delay")
H.raises(sim.when, "function expected", sim, 1, f16.engine_failure {})
H.raises(sim.when, "option 'delay' must be >= 0", sim, flip, function() end, { delay = -1 })

-- predicates returning the wrong type, raising
local w = H.trimmed()
w:when(function() return 1 end, function() end)
H.raises(w.step, "predicate must return a boolean, got number", w, 1)
local r = H.trimmed()
r:when(function() error("pred boom") end, function() end)
H.raises(r.step, "pred boom", r, 1)

-- on_step: commands, wrong types, raising
local c = H.trimmed()
c:on_step(function(s) return { aileron_rad = 0.05 } end)
c:step(50)
H.ok(c.state.aileron_rad > 0.04, "actuator follows the on_step command")
c:on_step(function() return 5 end)
H.raises(c.step, "on_step must return a table of commands or nil, got number", c, 1)
c:on_step(function() return { rudder_rad = "hard" } end)
H.raises(c.step, "command 'rudder_rad' must be a number", c, 1)
c:on_step(function() error("step boom") end)
H.raises(c.step, "step boom", c, 1)
H.raises(c.on_step, "function expected", c, 42)
c:on_step(nil)
c:step(1)

-- on_event: called with the event and the state; errors surface after the step
local e = H.trimmed()
local got
e:on_event(function(ev, s) got = { ev.type, ev.section, ev.fired_at, s.t } end)
e:schedule(0.05, f16.section_loss { section = "left_tip" })
e:step(10)
H.eq(got[1], "section_loss", "event type") H.eq(got[2], "left_tip", "section")
H.near(got[3], 0.05, 1e-12, "fired at the window end")
e:on_event(function() error("event boom") end)
e:inject(f16.section_loss { section = "right_tip" })
H.raises(e.step, "on_event: ", e, 1)

-- control_logic: runaway ramp composes on the channel
local k = H.trimmed()
local u0 = k.controls.aileron_rad
k:control_logic("aileron_left", function(t, u, s) return u + 0.01 * t end)
k:step(100)
H.ok(k:get("fcs/aileron-eff-rad") > u0 + 0.009, "runaway applied to the effective command")
local bad = H.trimmed()
bad:control_logic("rudder", function() return "x" end)
H.raises(bad.step, "control_logic(rudder) must return a finite number, got string", bad, 1)
local boom = H.trimmed()
boom:control_logic("rudder", function() error("logic boom") end)
H.raises(boom.step, "logic boom", boom, 1)
H.raises(boom.control_logic, "function expected", boom, "rudder", 3)
print("test_callbacks ok")
