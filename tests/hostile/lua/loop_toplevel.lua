-- An endless loop; run through 'f16damage test --timeout' (the CLI has no
-- option to lower the engine's 2e10-instruction budget).
local n = 0
while true do n = n + 1 end
