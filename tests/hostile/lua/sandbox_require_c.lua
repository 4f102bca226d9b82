-- A C module through require: no C searchers in the sandbox.
require "lpeg"
