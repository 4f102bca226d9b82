-- on_step commands: a misspelt command key is an error naming it (not a
-- silently ignored field); a reused command table is checked once.
local f16 = require "f16damage"
local H = require "t_helper"

local sim = H.trimmed()
sim:on_step(function(s) return { aileron = 0.1 } end)
H.raises(sim.step, "unknown command 'aileron'", sim, 1)

local sim2 = H.trimmed()
local cmd = { aileron_rad = 0.01 }
sim2:on_step(function(s) return cmd end)
sim2:step(10)
H.near(sim2.controls.aileron_rad, 0.01, 1e-15, "the known command applies")
cmd.rudder_rad = 0.0 -- still a known key
sim2:step(1)
print("test_on_step_commands ok")
