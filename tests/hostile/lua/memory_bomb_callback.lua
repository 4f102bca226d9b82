local f16 = require "f16damage"
local keep = {}
return f16.scenario {
  name = "memory_bomb_callback", until_s = 10,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:on_step(function(s) for i = 1, 1e5 do keep[#keep + 1] = {} end end)
    return sim
  end,
}
