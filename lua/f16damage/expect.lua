-- f16damage.expect: expectation constructors for scenario files. Each
-- returns {name=, kind=, paths={...}, stream=fn(env) -> {row=, finish=}}
-- evaluated by f16damage.scenario row by row as the run produces them
-- (nothing of the trajectory is stored) and, for bit_identical_until,
-- against the healthy run of the same setup stepped alongside. A
-- hand-written {name=, check=fn(run) -> passed, message} is called once at
-- the end with run = {summary=, sim=, last=}.
--
-- A predicate is either a function(sample) -> boolean[, message] where
-- sample.t is the time and sample["aero/alpha-rad"] (or sample.alpha_rad)
-- a recorded property, or a table {path, op, value} with op one of < <= >
-- >= == ~= and "abs<" "abs<=" "abs>" "abs>=" (compare |value|); the path
-- may be a state key (phi_rad for attitude/phi-rad). Each expectation
-- keeps where it was written (e.where, "file:line"), so a property the
-- run cannot record is reported there.
local internal = select(2, ...)
local M = {}

local TIME = "sim/time-sec"
local EPS_T = 1e-9

local ops = {
  ["<"] = function(a, b) return a < b end, ["<="] = function(a, b) return a <= b end,
  [">"] = function(a, b) return a > b end, [">="] = function(a, b) return a >= b end,
  ["=="] = function(a, b) return a == b end, ["~="] = function(a, b) return a ~= b end,
}
local op_names = { "<", "<=", ">", ">=", "==", "~=" }
for _, o in ipairs { "<", "<=", ">", ">=" } do
  ops["abs" .. o] = function(a, b) return ops[o](math.abs(a), b) end
  op_names[#op_names + 1] = "abs" .. o
end

-- A bad argument of a constructor: a bad input (exit 2) at where the
-- user called it ("file:line", or nil).
local function bad(where, what, name, msg)
  internal.input_error(0, ("%s%s%s: %s"):format(where and where .. ": " or "", what,
                                               name and ("('%s')"):format(tostring(name)) or "", msg))
end

-- compile(pred, what, name) -> fn(sample) -> ok[, message], paths, describe.
-- A {path, op, value} predicate returns no message: its describe(sample)
-- formats one, called only for the row that is reported (formatting it on
-- every row evaluated was most of the cost of a long `always`). Its path
-- is read through paths[1], which the runner replaces by the canonical
-- path (a state key becomes its property path) before the run.
local function compile(pred, what, name, where)
  if type(pred) == "function" then return pred, {}, nil end
  if type(pred) ~= "table" then
    bad(where, what, name, ("predicate must be a function or {path, op, value}, got %s"):format(type(pred)))
  end
  local path, op, value = pred[1], pred[2], pred[3]
  if type(path) ~= "string" then
    bad(where, what, name, ("predicate {path, op, value}: the path must be a string, got %s"):format(type(path)))
  end
  if not ops[op] then
    bad(where, what, name, ("unknown operator '%s' %s"):format(tostring(op), internal.hint("operators", tostring(op), op_names)))
  end
  if type(value) ~= "number" then
    bad(where, what, name, ("predicate {path, op, value}: the value must be a number, got %s"):format(type(value)))
  end
  local f, paths = ops[op], { path }
  return function(s)
    return f(s[paths[1]], value)
  end, paths, function(s)
    return ("%s = %.6g (want %s %.6g)"):format(paths[1], s[paths[1]], op, value)
  end
end

local function check_name(name, what, where)
  if type(name) ~= "string" then bad(where, what, nil, ("name (string) expected, got %s"):format(type(name))) end
end

-- Streaming expectations: stream(env) returns {row = fn(sample, i) ->
-- done, finish = fn(run) -> passed, message}. f16damage.scenario feeds
-- every recorded row, in order, to row (until it returns true: the verdict
-- is known) and then calls finish with run = {summary=, sim=, last=} (last:
-- the last row). Each keeps O(1) state, so memory stays flat whatever the
-- length of the run.

-- The rows with t0 <= t <= t1 must all satisfy fn (within, always).
local function all_rows(fn, describe, t0, t1, empty_msg)
  return function()
    local seen, fail = false, nil
    return {
      row = function(s)
        local t = s[TIME]
        if t > t1 + EPS_T then return true end
        if t < t0 - EPS_T then return false end
        seen = true
        local ok, msg = fn(s)
        if not ok then
          if msg == nil and describe then msg = describe(s) end
          fail = ("fails at t=%.4f s: %s"):format(t, msg or "predicate false")
          return true
        end
        return false
      end,
      finish = function()
        if not seen then return false, empty_msg end
        if fail then return false, fail end
        return true, "held"
      end,
    }
  end
end

--- expect.at(name, t_s, pred): pred holds at the first sample at or after t_s.
function M.at(name, t_s, pred)
  local where = internal.caller(2)
  check_name(name, "expect.at", where)
  local fn, paths, describe = compile(pred, "expect.at", name, where)
  return { name = name, kind = "at", paths = paths, where = where, stream = function()
    local passed, message
    return {
      row = function(s)
        local t = s[TIME]
        if t < t_s - EPS_T then return false end
        local ok, msg = fn(s)
        if msg == nil and describe then msg = describe(s) end
        passed = ok and true or false
        message = ("at t=%.4f s: %s"):format(t, msg or (ok and "true" or "false"))
        return true
      end,
      finish = function()
        if passed == nil then return false, ("the run ended before t=%g s"):format(t_s) end
        return passed, message
      end,
    }
  end }
end

--- expect.within(name, t0_s, t1_s, pred): pred holds at every sample in [t0, t1].
function M.within(name, t0_s, t1_s, pred)
  local where = internal.caller(2)
  check_name(name, "expect.within", where)
  local fn, paths, describe = compile(pred, "expect.within", name, where)
  return { name = name, kind = "within", paths = paths, where = where,
           stream = all_rows(fn, describe, t0_s, t1_s, ("no sample in [%g, %g] s"):format(t0_s, t1_s)) }
end

--- expect.always(name, pred): pred holds at every sample of the run.
function M.always(name, pred)
  local where = internal.caller(2)
  check_name(name, "expect.always", where)
  local fn, paths, describe = compile(pred, "expect.always", name, where)
  return { name = name, kind = "always", paths = paths, where = where,
           stream = all_rows(fn, describe, -math.huge, math.huge, "no sample") }
end

--- expect.eventually(name, pred[, t0_s, t1_s]): pred holds at some sample
--- (of the window when given).
function M.eventually(name, pred, t0_s, t1_s)
  local where = internal.caller(2)
  check_name(name, "expect.eventually", where)
  local fn, paths, describe = compile(pred, "expect.eventually", name, where)
  local t0, t1 = t0_s or -math.huge, t1_s or math.huge
  return { name = name, kind = "eventually", paths = paths, where = where, stream = function()
    local seen, held, last_msg = false, nil, nil
    -- a {path, op, value} predicate describes the last row of the window:
    -- keep its one value, not the row
    local path, last = paths[1], {}
    return {
      row = function(s)
        local t = s[TIME]
        if t > t1 + EPS_T then return true end
        if t < t0 - EPS_T then return false end
        seen = true
        local ok, msg = fn(s)
        if ok then
          held = ("holds at t=%.4f s"):format(t)
          return true
        end
        last_msg = msg
        if describe then last[path] = s[path] end
        return false
      end,
      finish = function()
        if not seen then return false, "no sample in the window" end
        if held then return true, held end
        if last_msg == nil and describe then last_msg = describe(last) end
        return false, ("never held%s"):format(last_msg and ("; last: " .. last_msg) or "")
      end,
    }
  end }
end

--- expect.final(name, pred): pred holds at the last sample.
function M.final(name, pred)
  local where = internal.caller(2)
  check_name(name, "expect.final", where)
  local fn, paths, describe = compile(pred, "expect.final", name, where)
  return { name = name, kind = "final", paths = paths, where = where, stream = function()
    return { finish = function(run)
      local s = run.last
      local ok, msg = fn(s)
      if ok then return true, "held" end
      if msg == nil and describe then msg = describe(s) end
      return false, ("fails at t=%.4f s: %s"):format(s[TIME], msg or "predicate false")
    end }
  end }
end

--- expect.summary(name, fn(summary) -> boolean[, message]): a check on the
--- run summary (events fired, min, max, final).
function M.summary(name, fn)
  local where = internal.caller(2)
  check_name(name, "expect.summary", where)
  if type(fn) ~= "function" then bad(where, "expect.summary", name, ("function expected, got %s"):format(type(fn))) end
  return { name = name, kind = "summary", paths = {}, where = where, stream = function()
    return { finish = function(run)
      local ok, msg = fn(run.summary)
      return ok and true or false, msg or (ok and "held" or "false")
    end }
  end }
end

--- expect.bit_identical_until(name, t_s): every recorded quantity equals
--- (==, bit for bit) the healthy run of the same setup at every sample
--- before t_s, and the runs differ in the sample interval that contains
--- t_s. The healthy reference (env.reference(): the setup run again with
--- every damage-adding call a no-op) is stepped in lockstep with the run
--- and only that far, then closed.
function M.bit_identical_until(name, t_s)
  local where = internal.caller(2)
  check_name(name, "expect.bit_identical_until", where)
  return { name = name, kind = "bit_identical_until", paths = {}, where = where, stream = function(env)
    local ref = env.reference()
    local paths = env.paths
    local passed, message
    local function done(p, m)
      passed, message = p, m
      ref.close()
      return true
    end
    return {
      row = function(s, i)
        ref.sync(i)
        local h = ref.sim
        local t = s[TIME]
        if t < t_s - EPS_T then
          for k = 1, #paths do
            local p = paths[k]
            local a, b = s[p], h:get(p)
            if a ~= b and not (a ~= a and b ~= b) then
              return done(false, ("%s differs at t=%.4f s: %.17g vs healthy %.17g"):format(p, t, a, b))
            end
          end
          return false
        end
        for k = 1, #paths do
          if s[paths[k]] ~= h:get(paths[k]) then
            return done(true, ("bit-identical before t=%g s, differs after"):format(t_s))
          end
        end
        if t > t_s + EPS_T then
          return done(false, ("identical to the healthy run after t=%g s too (no damage effect by t=%.4f s)"):format(t_s, t))
        end
        return false
      end,
      finish = function()
        ref.close()
        if passed == nil then return false, ("the run ended before t=%g s"):format(t_s) end
        return passed, message
      end,
    }
  end }
end

return M
