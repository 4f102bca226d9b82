-- Event fields: the profile-JSON spellings are accepted as aliases of the
-- short Lua names, and a misspelt or unknown field is an error rather than
-- a silently used default (a typo must not turn a half loss into a total one).
local f16 = require "f16damage"
local H = require "t_helper"

-- aliases: the same event either way
local a = f16.section_loss { section = "left_tip", loss_fraction = 0.4, trigger_time = 2 }
H.eq(a.fraction, 0.4, "loss_fraction is fraction")
H.eq(a.t, 2, "trigger_time is t")
local j = f16.control_failure { surface = "rudder", mode = "jam", jam_position_rad = 0.05 }
H.eq(j.position_rad, 0.05, "jam_position_rad is position_rad")
local g = f16.engine_failure { thrust_factor = 0, hard_failure = true }
H.eq(g.hard, true, "hard_failure is hard")

-- both spellings at once, unknown fields, wrong types
H.raises(f16.section_loss, "are the same", { section = "left_tip", fraction = 1, loss_fraction = 1 })
H.raises(f16.section_loss, "unknown event field 'fracton'", { section = "left_tip", fracton = 0.5 })
H.raises(f16.engine_failure, "unknown event field 'thrust'", { thrust = 0.5 })
H.raises(f16.engine_failure, "'hard': boolean expected", { hard = "yes" })
H.raises(f16.control_failure, "unknown event field 'efficency'",
         { surface = "rudder", mode = "efficiency_loss", efficency = 0.5 })
H.raises(f16.section_loss, "must be named", { "left_tip", 0.5 })

-- a constructed event goes through schedule unchanged
local sim = H.trimmed()
sim:schedule(1.0, a)
H.eq(#sim:profile(), 1, "scheduled")
