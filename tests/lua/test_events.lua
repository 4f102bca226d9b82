-- Event constructors, profile methods and their error paths.
local f16 = require "f16damage"
local H = require "t_helper"

local e = f16.section_loss { section = "left_tip", fraction = 0.5, t = 2, label = "half tip" }
H.eq(e.type, "section_loss", "type")
H.eq(e.fraction, 0.5, "fraction")
local c = f16.control_failure { surface = "rudder", mode = "jam", position_rad = 0.1, t = 1 }
H.eq(c.mode, "jam", "mode")
local g = f16.engine_failure { thrust_factor = 0.3, t = 3 }
H.eq(g.hard, false, "hard")
local s = f16.structural_change { mass_delta_kg = -200, cg_shift_m = { 0.1, 0, 0 }, t = 4 }
H.eq(s.cg_shift_m[1], 0.1, "cg shift")

-- bad argument types and values
H.raises(f16.section_loss, "table expected", 3)
H.raises(f16.section_loss, "'section' is required", {})
H.raises(f16.section_loss, "'fraction': number expected", { section = "x", fraction = "a lot" })
H.raises(f16.section_loss, "must be >= 0", { section = "x", t = -1 })
H.raises(f16.control_failure, "unknown failure mode 'broken'", { surface = "rudder", mode = "broken" })
H.raises(f16.structural_change, "'cg_shift_m': table of 3 numbers", { cg_shift_m = 1 })

local sim = H.trimmed()
-- unknown section / surface are reported with the C library's message
H.raises(sim.schedule, "schedule:", sim, 1, f16.section_loss { section = "no_such_section" })
H.raises(sim.schedule, "event expected", sim, 1, "not an event")
H.raises(sim.control_logic, "control_logic:", sim, "no_such_surface", function(t, u) return u end)
H.eq(#sim:profile(), 0, "nothing scheduled after the errors")

sim:schedule(1.0, e)
sim:schedule(c)
H.eq(#sim:profile(), 2, "profile count")
H.eq(sim:profile()[1].t, 1.0, "schedule(t, e) uses t")
sim:inject(g)            -- due now: fires in the next step
sim:step(1)
H.eq(#sim:events_fired(), 1, "the injected event fired in the next step")
H.eq(sim:events_fired()[1].event.type, "engine_failure", "fired type")

-- presets
local names = f16.presets()
H.ok(#names >= 7, "seven presets")
for _, n in ipairs(names) do sim:preset(n) H.ok(#sim:profile() >= 1, n .. " has events") end
H.raises(sim.preset, "preset:", sim, "NO_SUCH_PRESET")
sim:preset("stab_efficiency_step", { t = 2, mu = 0.4, surface = "stab_left" })
H.eq(sim:profile()[1].mode, "efficiency_loss", "stab step mode")
sim:preset("aileron_schedule", { t = 1, dt_between_s = 2, levels = { 0.8, 0.5, 0.2 } })
H.eq(#sim:profile(), 3, "aileron schedule levels")
sim:preset("rudder_loss", { t = 5 })
H.eq(sim:profile()[1].surface, "rudder", "rudder loss")
H.raises(sim.preset, "'levels' table required", sim, "aileron_schedule", { t = 1 })

-- random profiles: same seed, same profile
local p1 = sim:random_profile { seed = 42, events_min = 2, events_max = 4 }
local p2 = sim:random_profile { seed = 42, events_min = 2, events_max = 4 }
H.eq(#p1, #p2, "same count")
for i = 1, #p1 do H.eq(p1[i].t, p2[i].t, "same time") H.eq(p1[i].type, p2[i].type, "same type") end
H.raises(sim.random_profile, "seed must be an integer", sim, { seed = 1.5 })
H.raises(sim.random_profile, "unknown types entry 'meteor'", sim, { types = { "meteor" } })
sim:clear_profile()
H.eq(#sim:profile(), 0, "cleared")
H.raises(sim.load_profile, "load_profile:", sim, "does/not/exist.json")
print("test_events ok")
