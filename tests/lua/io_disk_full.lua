-- Run by ctest under a file-size limit (ulimit -f, SIGXFSZ ignored): the
-- log's writes fail part-way with EFBIG, as on a full disk. The run must
-- stop with the path and strerror, leave the partial data only as
-- "<path>.incomplete", nothing under the final name, and no temporary.
local H = require "t_helper"
local function exists(p) local f = io.open(p) if f then f:close() return true end return false end
for _, p in ipairs { "full.csv", "full.csv.incomplete", "full.json", "full.json.incomplete",
                     "full_profile.json" } do os.remove(p) end

local sim = H.trimmed()
local err = H.raises(sim.run, "full.csv: write failed: File too large", sim,
                     { until_s = 60, log = "full.csv" })
H.ok(err:find("^run: ") or err:find(": run: "), "says it is the run's output: " .. err)
H.ok(not exists "full.csv", "no truncated file under the final name")
H.ok(not exists "full.json", "no summary under the final name")
H.ok(exists "full.csv.incomplete", "the partial log kept as .incomplete")
H.ok(exists "full.json.incomplete", "the summary marked incomplete")
print("disk_full ok")
