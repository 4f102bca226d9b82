-- An infinite loop inside a control-logic callback (called by the C engine
-- under pcall): the budget error must reach the top level.
local f16 = require "f16damage"
local sim = f16.sim {}
sim:trim { altitude_m = 3000, airspeed_mps = 150 }
sim:control_logic("aileron_left", function(t, u) while true do end end)
pcall(sim.step, sim, 10)
sim:step(10)
