-- Run by a stock lua5.4 with package.cpath pointing at the built module:
-- require "f16damage" loads the same bindings and the embedded Lua library.
local f = require "f16damage"
assert(type(f.sim) == "function" and f.version:match("^%d+%.%d+%.%d+$"), "module table")
assert(type(f.expect.at) == "function", "embedded pure-Lua part")
local sim = f.sim {}
sim:trim { altitude_m = 3000, airspeed_mps = 150 }
sim:preset "WING_STRIKE_LEFT_TIP"
local s = sim:run { until_s = 12, every = 100 }
assert(#s.events == 1 and math.abs(s.events[1].t_s - 10) < 1e-9, "event fired")
assert(io.open ~= nil, "a stock interpreter keeps its own libraries")
print("stock require ok", f._VERSION)
