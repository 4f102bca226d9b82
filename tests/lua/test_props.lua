-- Property tree: get/set, units listing, handles, state view, errors.
local f16 = require "f16damage"
local H = require "t_helper"
local sim, tr = H.trimmed()

H.near(sim:get "velocities/vt-mps", 150, 1e-9, "vt")
H.eq(sim:get "aero/alpha-rad", tr.state.alpha_rad, "alpha")
H.eq(sim:get "fcs/throttle-cmd-norm", tr.controls.throttle, "throttle")
H.near(sim:get "inertia/mass-kg", 9295.48, 0.05, "mass")
H.ok(sim:get "propulsion/thrust-N" > 0, "thrust")
H.ok(sim:get "aero/qbar-Pa" > 10000, "qbar")
H.eq(sim:get "aero/delta/Mx", 0, "healthy deltas are zero")
H.eq(sim:get "damage/engine/thrust-factor", 1, "engine healthy")
H.eq(sim:get "damage/surface/rudder/mode", 0, "rudder healthy")

-- listing with units; every listed path can be read
local list = sim:properties()
H.ok(#list > 60, "many properties")
for _, p in ipairs(list) do
  H.ok(type(p.unit) == "string" and p.unit ~= "", p.path .. " has a unit")
  H.ok(type(sim:get(p.path)) == "number", p.path .. " readable")
end

-- set: commands, state, damage sections
sim:set("fcs/aileron-cmd-rad", 0.02)
H.eq(sim.controls.aileron_rad, 0.02, "aileron cmd")
sim:set("fcs/elevator-cmd-rad", -0.03)
H.eq(sim:get "fcs/stab-left-cmd-rad", -0.03, "elevator -> stab left")
sim:set("attitude/phi-rad", 0.2)
H.eq(sim.state.phi_rad, 0.2, "state set")
sim:set("damage/section/left_tip/loss", 0.5)
H.eq(sim:get "damage/section/left_tip/loss", 0.5, "loss applied now")
H.ok(sim:get "inertia/cg-y-m" ~= 0, "asymmetric loss moves the CG sideways")

-- errors
H.raises(sim.get, "unknown property 'aero/alpha-deg'", sim, "aero/alpha-deg")
H.raises(sim.get, "unknown property 'damage/section/no_such/loss'", sim, "damage/section/no_such/loss")
H.raises(sim.get, "string expected", sim, 42)
H.raises(sim.set, "is read-only", sim, "propulsion/thrust-N", 1)
H.raises(sim.set, "number expected", sim, "fcs/aileron-cmd-rad", "left")
H.raises(sim.set, "finite value", sim, "fcs/aileron-cmd-rad", 0 / 0)

-- handles: resolved once
local p = sim:property "velocities/p-rad_sec"
local ail = sim:property "fcs/aileron-cmd-rad"
H.eq(p(), p:get(), "call == get")
ail:set(0.0)
H.eq(sim:get "fcs/aileron-cmd-rad", 0.0, "handle set")
H.ok(tostring(p):find("rad/s", 1, true), "handle tostring has the unit")
H.raises(sim.property, "unknown property", sim, "nope")

-- the state view passed to callbacks
local seen
sim:on_step(function(s)
  seen = { s.t, s.alpha_rad, s["aero/alpha-rad"], s["propulsion/thrust-N"] }
  s["fcs/rudder-cmd-rad"] = 0.0
  return nil
end)
sim:step(1)
H.eq(seen[1], 0.0, "state.t")
H.eq(seen[2], seen[3], "alias == path")
H.ok(seen[4] > 0, "outputs through the view")
sim:on_step(function(s) return s.no_such_field end)
H.raises(sim.step, "unknown property 'no_such_field'", sim, 1)
print("test_props ok")
