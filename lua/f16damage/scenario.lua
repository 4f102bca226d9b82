-- f16damage.scenario: the suite runner for scenario tables. run(t, opts)
-- calls t.setup(ctx) for a sim, runs it to until_s recording the default
-- properties, t.record and the paths the expectations name, writes the
-- CSV/JSON outputs the engine asked for (f16damage run/test --csv/--json),
-- and, when opts.evaluate, evaluates t.expect. A bit_identical_until
-- expectation triggers a second, healthy run of the same setup (every
-- damage-adding call is a no-op in it). t.envelope (a policy string or an
-- envelope table) is applied to the sim setup returns. An expectation
-- whose check raises makes the run fail (outputs left *.incomplete).
-- Returns {{name=, passed=, message=}}.
local f16 = require "f16damage"

local M = {}

M.default_record = {
  "velocities/vt-mps", "aero/alpha-rad", "aero/beta-rad", "attitude/phi-rad",
  "attitude/theta-rad", "attitude/psi-rad", "velocities/p-rad_sec", "velocities/q-rad_sec",
  "velocities/r-rad_sec", "position/h-m", "propulsion/power-pct",
  -- the four actuator positions (the surface panel of `f16damage run`'s SVG)
  "fcs/stab-left-pos-rad", "fcs/stab-right-pos-rad", "fcs/aileron-pos-rad", "fcs/rudder-pos-rad",
}

local function paths_of(t)
  local seen, list = { ["sim/time-sec"] = true }, {}
  local function add(p)
    if not seen[p] then seen[p] = true list[#list + 1] = p end
  end
  for _, p in ipairs(M.default_record) do add(p) end
  for _, p in ipairs(t.record or {}) do add(p) end
  for _, e in ipairs(t.expect or {}) do
    for _, p in ipairs(e.paths or {}) do add(p) end
  end
  return list
end

local function make_sim(t, ctx)
  local sim = t.setup(ctx)
  if type(sim) ~= "userdata" or type(sim.run) ~= "function" then
    error(("%s: scenario '%s': setup must return a sim, got %s"):format(f16._where(t.setup), t.name, type(sim)), 0)
  end
  if t.envelope ~= nil then sim:set_envelope(t.envelope) end
  return sim
end

local function healthy_run(t, ctx, opts)
  f16._set_healthy(true)
  local ok, res = pcall(function()
    local sim = make_sim(t, ctx)
    local log = {}
    sim:run { until_s = opts.until_s, every = opts.every, properties = opts.paths, log = log }
    sim:close()
    return log
  end)
  f16._set_healthy(false)
  if not ok then error(res, 0) end
  return res
end

function M.run(t, opts)
  opts = opts or {}
  local ctx = f16._context()
  ctx.params = setmetatable({}, { __index = function(_, k) return f16.param(k) end })
  local until_s = ctx.until_s or t.until_s or 30
  local every = t.every or 1
  local paths = paths_of(t)
  local sim = make_sim(t, ctx)
  local log = {}
  local results = {}
  -- The expectations are evaluated inside the run (on_finish, before the
  -- outputs are committed): a check that raises is a fault of the scenario,
  -- not a verdict, so the run fails and its outputs stay *.incomplete.
  local function evaluate(summary)
    local run = { log = log, summary = summary, sim = sim }
    for _, e in ipairs(t.expect) do
      if e.needs_healthy and not run.healthy then
        run.healthy = healthy_run(t, ctx, { until_s = until_s, every = every, paths = paths })
      end
      local ok, passed, msg = pcall(e.check, run)
      if not ok then
        error(("expectation '%s' raised an error: %s"):format(tostring(e.name), tostring(passed)), 0)
      end
      results[#results + 1] = { name = e.name, passed = passed and true or false, message = msg or "" }
    end
  end
  local summary = sim:run { until_s = until_s, every = every, properties = paths, log = log,
                            csv = ctx.csv or t.csv, summary = ctx.json or t.summary,
                            on_finish = opts.evaluate and t.expect and evaluate or nil }
  sim:close()
  return results, summary, log
end

return M
