-- A structural change that leaves almost no mass: the state blows up and
-- the run must stop at that step, naming the time and the quantity.
local f16 = require "f16damage"
return f16.scenario {
  name = "diverge", until_s = 5,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:schedule(0.5, f16.structural_change { mass_delta_kg = -9295.4, inertia_delta_kgm2 = { -12874, -75673, -85552, 0, 0, 0 } })
    return sim
  end,
}
