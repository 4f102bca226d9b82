-- A runtime error while loading (line 3).
local t = {}
return t.missing.field
