-- The searchers are not reachable either.
package.searchers[2] = function() return load("return 1") end
