-- Grows a table until the memory limit; pcall must not swallow the error.
local keep = {}
while true do
  pcall(function()
    local t = {}
    for i = 1, 1e9 do t[i] = ("x"):rep(64) .. i end
    keep[#keep + 1] = t
  end)
end
