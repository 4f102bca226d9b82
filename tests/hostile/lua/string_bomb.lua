-- One huge allocation request.
local s = ("x"):rep(1 << 40)
return #s
