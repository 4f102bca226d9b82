-- Output failures: an output directory that does not exist or is not a
-- directory gives a clear error naming the path and the cause, no file
-- under the final name and no temporary left behind; the same for
-- save_profile. (Unsandboxed: reads the directory back.)
local H = require "t_helper"

local function exists(p) local f = io.open(p) if f then f:close() return true end return false end

local sim = H.trimmed()
-- a directory that does not exist
local err = H.raises(sim.run, "no_such_dir/a.csv: cannot create file: No such file or directory",
                     sim, { until_s = 0.1, log = "no_such_dir/a.csv" })
H.ok(err:find("run: cannot write the log", 1, true), "says which output")
-- a "directory" that is a regular file (root cannot bypass this one)
local f = assert(io.open("not_a_dir", "w")) f:write "x" f:close()
H.raises(sim.run, "not_a_dir/b.csv: cannot create file: Not a directory", sim,
         { until_s = 0.1, log = "not_a_dir/b.csv" })
H.raises(sim.run, "not_a_dir/b.json: cannot create file: Not a directory", sim,
         { until_s = 0.1, log = {}, summary = "not_a_dir/b.json" })
-- save_profile goes through the same atomic path
sim:preset "WING_STRIKE_LEFT_TIP"
H.raises(sim.save_profile, "save_profile: not_a_dir/p.json: cannot create file: Not a directory",
         sim, "not_a_dir/p.json")
H.raises(sim.save_profile, "no_such_dir/p.json: cannot create file", sim, "no_such_dir/p.json")
os.remove "not_a_dir"

-- a complete run leaves no temporary beside its outputs
os.remove "err_ok.csv" os.remove "err_ok.json"
sim:reset()
sim:run { until_s = 0.5, log = "err_ok.csv" }
H.ok(exists "err_ok.csv" and exists "err_ok.json", "outputs in place")
sim:save_profile "err_ok_profile.json"
H.ok(exists "err_ok_profile.json", "profile in place")
-- an old complete output does not survive a failed run under its name
sim:on_step(function(v) if v.t > 0.2 then error("stop") end end)
H.raises(sim.run, "stop", sim, { until_s = 1, log = "err_ok.csv" })
H.ok(not exists "err_ok.csv" and not exists "err_ok.json", "old outputs removed")
H.ok(exists "err_ok.csv.incomplete" and exists "err_ok.json.incomplete", "incomplete markers")
print("test_io_errors ok")
