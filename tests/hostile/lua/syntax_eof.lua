-- Unterminated function: the error is at <eof>.
return { setup = function()
