-- f16damage (init.lua): the module table. The C bindings (sim, event
-- constructors, presets, param, seed) arrive as the chunk's argument; this
-- file adds the pure-Lua helpers: scenario{} (checks a scenario table),
-- expect (expectation constructors), random (Monte-Carlo helpers) and
-- controllers (a small stability-augmentation controller).
local M = ...

M.expect = require "f16damage.expect"
M.random = require "f16damage.random"
M.controllers = require "f16damage.controllers"

local known = { name = true, description = true, seed = true, setup = true, until_s = true,
                every = true, record = true, expect = true, csv = true, summary = true,
                tags = true, envelope = true }

--- f16damage.scenario{name=, setup=fn(ctx) -> sim, until_s=, every=, record={paths},
--- expect={...}, envelope=policy|{policy=, limits...}}: checks the table and
--- returns it (the file returns this).
function M.scenario(t)
  if type(t) ~= "table" then error("scenario: table expected", 2) end
  for k in pairs(t) do
    if not known[k] then error(("scenario: unknown field '%s'"):format(tostring(k)), 2) end
  end
  if type(t.name) ~= "string" then error("scenario: 'name' (string) required", 2) end
  if type(t.setup) ~= "function" then error("scenario: 'setup' (function returning a sim) required", 2) end
  if t.until_s ~= nil and type(t.until_s) ~= "number" then error("scenario: 'until_s' must be a number", 2) end
  for i, e in ipairs(t.expect or {}) do
    if type(e) ~= "table" or (type(e.stream) ~= "function" and type(e.check) ~= "function") then
      error(("scenario: expect[%d] is not an expectation (use f16damage.expect.*)"):format(i), 2)
    end
  end
  return t
end

--- f16damage.run_scenario(t[, opts]): runs a scenario table here (what
--- `f16damage test` does); returns the result list.
function M.run_scenario(t, opts)
  return require("f16damage.scenario").run(t, opts or { evaluate = true })
end

return M
