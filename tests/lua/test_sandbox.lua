-- The sandbox: no process, file, C-module or bytecode access; seeded random.
local f16 = require "f16damage"
local H = require "t_helper"
H.eq(os.execute, nil, "os.execute") H.eq(os.remove, nil, "os.remove") H.eq(os.exit, nil, "os.exit")
H.eq(io.popen, nil, "io.popen") H.eq(io.open, nil, "io.open") H.eq(package.loadlib, nil, "loadlib")
H.eq(debug, nil, "debug") H.eq(dofile, nil, "dofile") H.eq(loadfile, nil, "loadfile")
H.eq(string.dump, nil, "string.dump")
H.eq(package.cpath, "", "no C path")
H.raises(require, "module 'socket.core' not found", "socket.core")
local bytecode = "\27Lua\84\0" .. ("x"):rep(40)
local fn, err = load(bytecode)
H.eq(fn, nil, "binary chunk refused") H.ok(err:find("binary", 1, true), err)
H.eq(load("return 1 + 1")(), 2, "text chunks load")
-- deterministic random: the scenario seed
math.randomseed(f16.seed())
local a = { math.random(), math.random(1, 100) }
math.randomseed()
local b = { math.random(), math.random(1, 100) }
H.eq(a[1], b[1], "same seed, same numbers") H.eq(a[2], b[2], "same integers")
H.eq(f16.param("missing", 7), 7, "param default")
io.write("") -- allowed: standard output
-- the package table is a read-only view: no re-pointing require at the system
H.raises(function() package.path = "/etc/?" end, "the package table is read-only")
H.raises(function() package.cpath = "/usr/lib/?.so" end, "the package table is read-only")
H.eq(package.searchers, nil, "searchers hidden")
H.eq(package.loaded.package, package, "package.loaded.package is the view")
H.ok(not package.path:find("/etc", 1, true), "path unchanged")
H.raises(require, "not found", "/etc/passwd")
H.raises(require, "not found", "../../../../etc/passwd")
-- outputs: relative paths under the output directory only
local sim = f16.sim {}
H.raises(function() sim:save_profile("/tmp/f16d_sandbox_escape.json") end, "is absolute")
H.raises(function() sim:save_profile("../f16d_sandbox_escape.json") end, "contains '..'")
H.raises(function() sim:save_profile("a/../../f16d_sandbox_escape.json") end, "contains '..'")
H.raises(function() sim:run { until_s = 0, log = "/tmp/f16d_sandbox_escape.csv" } end,
         "run: output path '/tmp/f16d_sandbox_escape.csv' is absolute")
H.raises(function() sim:run { until_s = 0, csv = "../x.csv" } end, "contains '..'")
H.raises(function() sim:run { until_s = 0, summary = "/tmp/x.json" } end, "is absolute")
sim:save_profile("sandbox_saved_profile.json") -- relative: allowed
print("test_sandbox ok")
