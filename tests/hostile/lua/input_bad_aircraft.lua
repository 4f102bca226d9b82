-- A malformed geometry file opened by the scenario: a bad input (exit 2), not a script bug.
local f16 = require "f16damage"
f16.sim { aircraft = "empty_input.json" } -- an empty file beside this one
