-- An endless loop: stopped by the instruction budget ('f16damage run
-- --instructions') or by the suite runner's per-file timeout.
local n = 0
while true do n = n + 1 end
