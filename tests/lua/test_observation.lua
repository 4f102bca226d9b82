-- sim:observation(): the plant state (17 values, f16d_state order, SI),
-- f_s of every section in geometry order, then the thrust factor.
local f16 = require "f16damage"
local H = require "t_helper"

local sim = H.trimmed()
sim:preset "BIRDSTRIKE_COMPOUND"   -- t = 5 s: right_mid 0.2, thrust factor 0.3
sim:step(600)
local o = sim:observation()
H.eq(#o, 17 + 13 + 1, "length")
H.eq(o[1], sim:get("velocities/vt-mps"), "airspeed first")
H.eq(o[12], sim:get("position/h-m"), "altitude at 12")
H.eq(o[17 + 5], 0.2, "right_mid is the 5th section")
H.eq(o[#o], 0.3, "thrust factor last")
print("test_observation ok")
