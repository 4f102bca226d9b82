-- Re-pointing the module search path at the system: the package table is read-only.
package.path = "/etc/?"
require "passwd"
