local f16 = require "f16damage"
return f16.scenario {
  name = "when_predicate_error", until_s = 1,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:when(function(s) return s.no_such_thing.x end, f16.engine_failure { thrust_factor = 0 })
    return sim
  end,
}
