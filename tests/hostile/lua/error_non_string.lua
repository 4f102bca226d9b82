-- An error object that is a table whose __tostring itself raises.
error(setmetatable({}, { __tostring = function() error("nested") end }))
