"""Runs a command with its stderr on a pseudo-terminal and prints what it wrote there.

    python3 on_tty.py [NAME=VALUE ...] -- COMMAND ARG...

The NAME=VALUE pairs are set in the command's environment (NAME= unsets NAME), so a test can
see what `--color=auto` does on a terminal, with and without NO_COLOR. Exits with the
command's status. stdout stays a pipe (inherited from the caller).
"""
import os
import pty
import subprocess
import sys

split = sys.argv.index("--")
env = dict(os.environ)
for pair in sys.argv[1:split]:
    name, _, value = pair.partition("=")
    if value:
        env[name] = value
    else:
        env.pop(name, None)
controller, terminal = pty.openpty()
proc = subprocess.Popen(sys.argv[split + 1:], stderr=terminal, env=env)
os.close(terminal)
chunks = []
while True:
    try:
        data = os.read(controller, 65536)
    except OSError:  # EIO: the terminal's last writer is gone
        break
    if not data:
        break
    chunks.append(data)
status = proc.wait()
# A terminal turns "\n" into "\r\n"; give the text back as the command wrote it.
sys.stdout.buffer.write(b"".join(chunks).replace(b"\r\n", b"\n"))
sys.exit(status)
