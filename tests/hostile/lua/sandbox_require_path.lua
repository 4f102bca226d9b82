-- A module name that is a path: modules come only from the scenario directory.
require "../../../../../../etc/passwd"
