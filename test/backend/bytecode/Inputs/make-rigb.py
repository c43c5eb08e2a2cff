"""Writes a one-plug, one-expression .rigb by hand, following docs/bytecode.md:
plug "a.x", expression a.x = <code byte> with one constant 2.0. Usage: make-rigb.py OUT CODEBYTE"""
import struct
import sys

def fnv1a32(data):
    h = 2166136261
    for b in data:
        h = ((h ^ b) * 16777619) & 0xFFFFFFFF
    return h

out, code = sys.argv[1], int(sys.argv[2], 0)
name = b"a.x"
plugs = struct.pack("<III", fnv1a32(name), 0, len(name))
pool = name + bytes((-len(name)) % 4)
record = struct.pack("<IfHHHBB", 0, 0.0, 0, 1, 1, 1, 1) + struct.pack("<f", 2.0) + bytes([code]) + bytes(3)
size = 32 + len(plugs) + len(pool) + len(record)
header = b"RIGB" + struct.pack("<HBBIIIIHHI", 1, 1, 0, size, 1, 1, len(name), 1, 1, 0)
open(out, "wb").write(header + plugs + pool + record)
