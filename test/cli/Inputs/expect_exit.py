"""Runs a command and succeeds exactly when it exits with the given status.

    python3 expect_exit.py STATUS COMMAND ARG...

The command's stdout and stderr pass through. lit's shell has no `$?`, and `not` accepts
any failure; the exit-code tests need to tell 1 (input error) from 2 (usage error), and
both from a crash (a signal: reported as such).
"""
import subprocess
import sys

want = int(sys.argv[1])
got = subprocess.call(sys.argv[2:])
if got != want:
    what = "signal %d" % -got if got < 0 else "exit status %d" % got
    sys.stderr.write("expect_exit.py: %s ended with %s, expected exit status %d\n"
                     % (sys.argv[2], what, want))
    sys.exit(1)
