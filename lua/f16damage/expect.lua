-- f16damage.expect: expectation constructors for scenario files. Each
-- returns {name=, kind=, paths={...}, check=fn(run) -> passed, message}
-- evaluated by f16damage.scenario on the recorded trajectory (`run.log`:
-- one array per property path, "sim/time-sec" for time) and, for
-- bit_identical_until, the healthy run of the same setup.
--
-- A predicate is either a function(sample) -> boolean[, message] where
-- sample.t is the time and sample["aero/alpha-rad"] a recorded property,
-- or a table {path, op, value} with op one of < <= > >= == ~= and
-- "abs<" "abs<=" "abs>" "abs>=" (compare |value|).
local M = {}

local TIME = "sim/time-sec"
local EPS_T = 1e-9

local ops = {
  ["<"] = function(a, b) return a < b end, ["<="] = function(a, b) return a <= b end,
  [">"] = function(a, b) return a > b end, [">="] = function(a, b) return a >= b end,
  ["=="] = function(a, b) return a == b end, ["~="] = function(a, b) return a ~= b end,
}
for _, o in ipairs { "<", "<=", ">", ">=" } do
  ops["abs" .. o] = function(a, b) return ops[o](math.abs(a), b) end
end

-- A reusable view of row i of a log.
local function sampler(log)
  local row = 1
  local view = setmetatable({}, {
    __index = function(_, k)
      if k == "t" then k = TIME end
      local col = log[k]
      if type(col) ~= "table" then
        error(("property '%s' is not recorded (add it to the scenario's record list)"):format(tostring(k)), 2)
      end
      return col[row]
    end,
  })
  return function(i) row = i return view end
end

-- compile(pred, where) -> fn(sample) -> ok[, message], paths, describe.
-- A {path, op, value} predicate returns no message: its describe(sample)
-- formats one, called only for the row that is reported (formatting it on
-- every row evaluated was most of the cost of a long `always`).
local function compile(pred, where)
  if type(pred) == "function" then return pred, {}, nil end
  if type(pred) == "table" and type(pred[1]) == "string" and ops[pred[2]] and type(pred[3]) == "number" then
    local path, op, value = pred[1], pred[2], pred[3]
    local f = ops[op]
    return function(s)
      return f(s[path], value)
    end, { path }, function(s)
      return ("%s = %.6g (want %s %.6g)"):format(path, s[path], op, value)
    end
  end
  error(where .. ": predicate must be a function or {path, op, value}", 3)
end

local function check_name(name, where)
  if type(name) ~= "string" then error(where .. ": name (string) expected", 3) end
end

local function eval_rows(run, fn, i0, i1, want_all, describe)
  local at = sampler(run.log)
  local t = run.log[TIME]
  local last_msg
  for i = i0, i1 do
    local ok, msg = fn(at(i))
    if want_all and not ok then
      if msg == nil and describe then msg = describe(at(i)) end
      return false, ("fails at t=%.4f s: %s"):format(t[i], msg or "predicate false")
    elseif not want_all and ok then
      return true, ("holds at t=%.4f s"):format(t[i])
    end
    last_msg = msg
  end
  if want_all then return true, "held" end
  if last_msg == nil and describe and i1 >= i0 then last_msg = describe(at(i1)) end
  return false, ("never held%s"):format(last_msg and ("; last: " .. last_msg) or "")
end

-- Index range of samples with t0 <= t <= t1.
local function window(run, t0, t1)
  local t = run.log[TIME]
  local i0, i1 = nil, nil
  for i = 1, run.log.n do
    if t[i] >= t0 - EPS_T and t[i] <= t1 + EPS_T then
      i0 = i0 or i
      i1 = i
    end
  end
  return i0, i1
end

--- expect.at(name, t_s, pred): pred holds at the first sample at or after t_s.
function M.at(name, t_s, pred)
  check_name(name, "expect.at")
  local fn, paths, describe = compile(pred, "expect.at")
  return { name = name, kind = "at", paths = paths, check = function(run)
    local t = run.log[TIME]
    for i = 1, run.log.n do
      if t[i] >= t_s - EPS_T then
        local sample = sampler(run.log)(i)
        local ok, msg = fn(sample)
        if msg == nil and describe then msg = describe(sample) end
        return ok and true or false, ("at t=%.4f s: %s"):format(t[i], msg or (ok and "true" or "false"))
      end
    end
    return false, ("the run ended before t=%g s"):format(t_s)
  end }
end

--- expect.within(name, t0_s, t1_s, pred): pred holds at every sample in [t0, t1].
function M.within(name, t0_s, t1_s, pred)
  check_name(name, "expect.within")
  local fn, paths, describe = compile(pred, "expect.within")
  return { name = name, kind = "within", paths = paths, check = function(run)
    local i0, i1 = window(run, t0_s, t1_s)
    if not i0 then return false, ("no sample in [%g, %g] s"):format(t0_s, t1_s) end
    return eval_rows(run, fn, i0, i1, true, describe)
  end }
end

--- expect.always(name, pred): pred holds at every sample of the run.
function M.always(name, pred)
  check_name(name, "expect.always")
  local fn, paths, describe = compile(pred, "expect.always")
  return { name = name, kind = "always", paths = paths, check = function(run)
    return eval_rows(run, fn, 1, run.log.n, true, describe)
  end }
end

--- expect.eventually(name, pred[, t0_s, t1_s]): pred holds at some sample
--- (of the window when given).
function M.eventually(name, pred, t0_s, t1_s)
  check_name(name, "expect.eventually")
  local fn, paths, describe = compile(pred, "expect.eventually")
  return { name = name, kind = "eventually", paths = paths, check = function(run)
    local i0, i1 = window(run, t0_s or -math.huge, t1_s or math.huge)
    if not i0 then return false, "no sample in the window" end
    return eval_rows(run, fn, i0, i1, false, describe)
  end }
end

--- expect.final(name, pred): pred holds at the last sample.
function M.final(name, pred)
  check_name(name, "expect.final")
  local fn, paths, describe = compile(pred, "expect.final")
  return { name = name, kind = "final", paths = paths, check = function(run)
    return eval_rows(run, fn, run.log.n, run.log.n, true, describe)
  end }
end

--- expect.summary(name, fn(summary) -> boolean[, message]): a check on the
--- run summary (events fired, min, max, final).
function M.summary(name, fn)
  check_name(name, "expect.summary")
  if type(fn) ~= "function" then error("expect.summary: function expected", 2) end
  return { name = name, kind = "summary", paths = {}, check = function(run)
    local ok, msg = fn(run.summary)
    return ok and true or false, msg or (ok and "held" or "false")
  end }
end

--- expect.bit_identical_until(name, t_s): every recorded quantity equals
--- (==, bit for bit) the healthy run of the same setup at every sample
--- before t_s, and the runs differ somewhere after it.
function M.bit_identical_until(name, t_s)
  check_name(name, "expect.bit_identical_until")
  return { name = name, kind = "bit_identical_until", needs_healthy = true, paths = {},
    check = function(run)
      local h = run.healthy
      local t = run.log[TIME]
      local differs_after = false
      for path, col in pairs(run.log) do
        local hc = h[path]
        if type(col) == "table" and type(hc) == "table" then
          for i = 1, run.log.n do
            if t[i] < t_s - EPS_T then
              if col[i] ~= hc[i] and not (col[i] ~= col[i] and hc[i] ~= hc[i]) then
                return false, ("%s differs at t=%.4f s: %.17g vs healthy %.17g"):format(path, t[i], col[i], hc[i])
              end
            elseif col[i] ~= hc[i] then
              differs_after = true
            end
          end
        end
      end
      if not differs_after then return false, "identical to the healthy run after t too (no damage effect)" end
      return true, ("bit-identical before t=%g s, differs after"):format(t_s)
    end }
end

return M
