-- A script bug after a caught bad-file error is still a runtime error (exit 3).
local f16 = require "f16damage"
pcall(function() f16.sim {}:load_profile("empty_input.json") end)
local x = nil
x.y = 1
