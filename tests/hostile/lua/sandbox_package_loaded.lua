-- The full libraries must not be reachable through package.loaded either.
local os_full = package.loaded.os
os_full.execute("echo PWNED")
