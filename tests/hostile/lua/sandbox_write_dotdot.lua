-- Writes go only under the output directory: no "..".
local f16 = require "f16damage"
local sim = f16.sim {}
sim:trim { altitude_m = 3000, airspeed_mps = 150 }
sim:run { until_s = 0.1, log = "../escaped.csv" }
