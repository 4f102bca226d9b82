-- A syntax error on line 4: exit 2 with file:line.
return {
  name = "syntax"
  until_s = 1,
}
