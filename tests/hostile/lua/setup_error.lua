local f16 = require "f16damage"
return f16.scenario {
  name = "setup_error",
  setup = function() error("setup exploded") end,
}
