-- Suite fixture: a syntax error; the file cannot be loaded (exit 2).
return {
  name = "syntax_error"
  setup = function() end
