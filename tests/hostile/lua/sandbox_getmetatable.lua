-- The string metatable's __index is the (reduced) string table: no dump.
local mt = getmetatable("")
mt.__index.dump(print)
