local f16 = require "f16damage"
return f16.scenario {
  name = "on_event_error", until_s = 1,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:schedule(0.1, f16.section_loss { section = "left_tip" })
    sim:on_event(function(ev, s) error("on_event exploded") end)
    return sim
  end,
}
