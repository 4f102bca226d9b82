-- A binary chunk through load, even when asked for mode "b".
local chunk = "\27Lua\x54\0\x19\x93\r\n\x1a\n\4\8\8\x78\x56\0\0\0\0\0\0\0\0\0\0\0\x28\x77\x40"
local f, err = load(chunk, "=bytecode", "b")
if not f then error(err) end
return f()
