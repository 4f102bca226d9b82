os.execute("echo PWNED > pwned.txt")
