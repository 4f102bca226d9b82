-- Grows a table until the engine's memory limit; pcall must not hide it.
local keep = {}
while true do
  pcall(function()
    for i = 1, 1e9 do keep[#keep + 1] = ("x"):rep(1024) .. i end
  end)
end
