local f16 = require "f16damage"
return f16.scenario {
  name = "recursion_in_callback", until_s = 1,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    local function deep(n) return deep(n + 1) + 1 end
    sim:control_logic("rudder", function(t, u, s) return deep(1) end)
    return sim
  end,
}
