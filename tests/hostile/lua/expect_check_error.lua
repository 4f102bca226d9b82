-- A check function that raises: a fault in the scenario, not a verdict.
local f16 = require "f16damage"
return f16.scenario {
  name = "expect_check_error", until_s = 0.1,
  setup = function() local sim = f16.sim {} sim:trim { altitude_m = 3000, airspeed_mps = 150 } return sim end,
  expect = { { name = "boom", check = function(run) error("check exploded") end } },
}
