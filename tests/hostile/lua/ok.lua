-- A well-behaved scenario: the baseline (exit 0, outputs under their names).
local f16 = require "f16damage"
return f16.scenario {
  name = "ok", until_s = 0.5,
  setup = function() local sim = f16.sim {} sim:trim { altitude_m = 3000, airspeed_mps = 150 } return sim end,
  expect = { f16.expect.final("ran", { "sim/time-sec", ">", 0.4 }) },
}
