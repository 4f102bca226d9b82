{name = "bad", setup = function() return 42 end, expect = {{name = "e", check = function() error("boom") end}}}
