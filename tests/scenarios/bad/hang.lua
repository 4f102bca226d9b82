-- Suite fixture: never returns; the runner must kill it at --timeout and go on.
while true do end
