-- A malformed profile file opened by the scenario: exit 2.
local f16 = require "f16damage"
f16.sim {}:load_profile("empty_input.json") -- an empty file beside this one
