-- An endless loop inside a coroutine, also guarded by pcall: the budget
-- hook must reach coroutines too.
local co = coroutine.wrap(function() while true do end end)
while true do pcall(co) end
