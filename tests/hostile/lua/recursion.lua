-- Runaway recursion: a stack overflow, reported, not a crash.
local function down(n) return down(n + 1) + 1 end
return down(1)
