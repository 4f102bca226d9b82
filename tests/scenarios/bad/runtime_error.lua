-- Suite fixture: setup raises; a runtime error is an error case, not a load error.
local f16 = require "f16damage"
return f16.scenario {
  name = "runtime_error",
  setup = function(ctx) error("setup failed on purpose") end,
}
