-- A structural change that leaves almost no mass (80 g, with an inertia
-- tensor that is still a rigid body's: Ixx 0.85, Iyy 0.63, Izz 0.52 kg m^2,
-- so the physical-aircraft check lets it through): the state blows up and
-- the run must stop at that step, naming the time and the quantity.
local f16 = require "f16damage"
return f16.scenario {
  name = "diverge", until_s = 5,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:schedule(0.5, f16.structural_change { mass_delta_kg = -9295.4, inertia_delta_kgm2 = { -12874, -75673, -85551.6, 0, -1331.41, 0 } })
    return sim
  end,
}
