-- An infinite loop that tries to swallow the budget error with pcall; the
-- engine must still stop it with "instruction budget exceeded".
local n = 0
while true do
  pcall(function() while true do n = n + 1 end end)
end
