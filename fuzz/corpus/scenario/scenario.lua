{name = "fuzz", until_s = 0.04, every = 1, record = {"aero/alpha-rad"},
 setup = function(ctx) local f = require "f16damage"; local s = f.sim{dt = 0.01}; s:trim{altitude_m = 3000, airspeed_mps = 150}; s:schedule(f.section_loss{section = "left_tip", t = 0.01}); return s end,
 expect = {{name = "ok", check = function(run) return true end}}}
