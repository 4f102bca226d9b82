-- A runtime error in an on_step callback: the message must carry this
-- file's name and line, and the traceback.
local f16 = require "f16damage"
local sim = f16.sim {}
sim:trim { altitude_m = 3000, airspeed_mps = 150 }
sim:on_step(function(s) error("boom in on_step") end)
sim:run { until_s = 1 }
