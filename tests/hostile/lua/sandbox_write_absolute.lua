-- Writes go only under the output directory: no absolute path.
local f16 = require "f16damage"
f16.sim {}:save_profile("/tmp/f16d_hostile_pwned.json")
