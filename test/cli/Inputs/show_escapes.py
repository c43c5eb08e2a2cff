"""Copies stdin to stdout with each ESC byte written as the two characters \\e, so FileCheck
can match ANSI color sequences: "\\e[0;1;31m" is bold red."""
import sys

sys.stdout.buffer.write(sys.stdin.buffer.read().replace(b"\x1b", b"\\e"))
