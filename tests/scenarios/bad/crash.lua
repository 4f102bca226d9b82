-- Suite fixture: the tests set F16DAMAGE_TEST_CRASH_ON=crash.lua so the
-- worker running this file dies by a signal (the runner must report a
-- crash and go on). Without that variable it passes.
local f16 = require "f16damage"
return f16.scenario {
  name = "crash",
  until_s = 0.1,
  setup = function(ctx) return f16.sim {} end,
  expect = { f16.expect.final("ran", { "sim/time-sec", ">", 0 }) },
}
