-- RUDDER_LOST: the rudder is lost at 5 s. A rudder doublet at 8 s yaws the
-- healthy aircraft but does nothing to the damaged one.
local f16 = require "f16damage"
local X = f16.expect

local function doublet(s)
  if s.t >= 8 and s.t < 9 then return { rudder_rad = 0.1 } end
  if s.t >= 9 and s.t < 10 then return { rudder_rad = -0.1 } end
  return { rudder_rad = 0 }
end

return f16.scenario {
  name = "preset RUDDER_LOST",
  until_s = 12,
  setup = function()
    local sim = f16.sim {}
    sim:trim { altitude_m = 3000, airspeed_mps = 150 }
    sim:preset "RUDDER_LOST"
    sim:on_step(doublet)
    return sim
  end,
  record = { "fcs/rudder-eff-rad", "damage/surface/rudder/mode" },
  expect = {
    X.bit_identical_until("healthy until 5 s", 5),
    X.within("rudder channel dead", 5.01, 12, { "fcs/rudder-eff-rad", "==", 0 }),
    X.always("no yaw from the doublet", { "velocities/r-rad_sec", "abs<", 1e-9 }),
    X.final("mode is lost", { "damage/surface/rudder/mode", "==", 3 }),
  },
}
