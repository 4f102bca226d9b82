local f16 = require "f16damage"
return f16.scenario {
  name = "setup_wrong_type",
  setup = function() return 42 end,
}
