io.popen("echo PWNED")
