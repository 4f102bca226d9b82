-- t_helper: tiny assertions for the Lua-level tests.
local H = {}

function H.raises(fn, pattern, ...)
  local ok, err = pcall(fn, ...)
  if ok then error(("expected an error matching '%s'"):format(pattern), 2) end
  if not tostring(err):find(pattern, 1, true) then
    error(("error '%s' does not contain '%s'"):format(tostring(err), pattern), 2)
  end
  return err
end

function H.eq(a, b, what)
  if a ~= b then error(("%s: got %s, expected %s"):format(what or "eq", tostring(a), tostring(b)), 2) end
end

function H.near(a, b, tol, what)
  if math.abs(a - b) > tol then
    error(("%s: got %.12g, expected %.12g +- %g"):format(what or "near", a, b, tol), 2)
  end
end

function H.ok(v, what) if not v then error((what or "assertion") .. " failed", 2) end end

function H.trimmed(opts)
  local f16 = require "f16damage"
  local sim = f16.sim(opts or {})
  local tr = sim:trim { altitude_m = 3000, airspeed_mps = 150 }
  return sim, tr
end

return H
