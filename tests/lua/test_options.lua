-- Option tables reject unknown keys (naming the key and the accepted ones)
-- before any mutation; trim{} has no hidden defaults.
local f16 = require "f16damage"
local H = require "t_helper"

H.raises(f16.sim, "sim: unknown option 'integrater' (accepted: aircraft, dt, integrator",
         { integrater = "euler" })
local sim = f16.sim {}
H.raises(function() sim:trim {} end, "trim: 'altitude_m' and 'airspeed_mps' are required")
H.raises(function() sim:trim { altitude_m = 3000 } end, "'airspeed_mps' are required")
H.raises(function() sim:trim { altitude_m = 3000, airspeed = 150 } end,
         "trim: unknown option 'airspeed' (accepted: altitude_m, airspeed_mps")
H.eq(sim.steps, 0, "no trim ran")
local tr = sim:trim { altitude_m = 2000, airspeed_mps = 140 }
H.near(tr.state.altitude_m, 2000, 1e-9, "trim at the altitude asked")
local before = sim.state
H.raises(function() sim:set_state { phi = 0.1 } end,
         "set_state: unknown field 'phi' (accepted: airspeed_mps, alpha_rad")
H.eq(sim.state.phi_rad, before.phi_rad, "set_state changed nothing")
H.raises(function() sim:set_controls { aileron = 0.1 } end,
         "set_controls: unknown field 'aileron' (accepted: throttle")
H.eq(sim.controls.aileron_rad, tr.controls.aileron_rad, "set_controls changed nothing")
H.raises(function() sim:run { until_s = 0.1, evry = 2 } end, "run: unknown option 'evry'")
H.eq(sim.steps, 0, "run did not step")
H.raises(function() sim:set_envelope { policy = "stop", alpha_max = 1 } end,
         "set_envelope: envelope: unknown field 'alpha_max' (accepted: policy")
H.raises(function() sim:random_profile { sead = 3 } end,
         "random_profile: unknown option 'sead' (accepted: seed")
H.raises(function() sim:when(function() return true end, f16.engine_failure {}, { delai = 1 }) end,
         "when: unknown option 'delai' (accepted: persistent, continuous, delay; did you mean 'delay'?)")
H.raises(function() sim:preset("rudder_loss", { time = 2 }) end,
         "rudder_loss: unknown option 'time' (accepted: t)")
H.raises(function() f16.section_loss { section = "left_wing_tip", fractoin = 1 } end,
         "section_loss: unknown event field 'fractoin' (accepted: type, t")
H.raises(function() sim:set_controls { [1] = 0.5 } end, "fields must be named")
H.eq(#sim:profile(), 0, "nothing scheduled")

-- A failure of the damage handle reports its own message, not the sim's
-- previous one.
H.raises(function() sim:set_controls { throttle = 2 } end, "throttle")
local err = H.raises(function() sim:control_logic("no_such_surface", function(_, u) return u end) end,
                     "no_such_surface")
H.ok(not err:find("throttle", 1, true), "stale message: " .. err)
print("test_options ok")
