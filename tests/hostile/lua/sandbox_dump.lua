-- string.dump is gone, so bytecode cannot even be made.
local b = string.dump(function() return 1 end)
return load(b)()
