"""Writes a one-plug, one-expression .rigb (format version 2) by hand, following docs/bytecode.md:
plug "a.x", expression a.x = <code byte> with one constant 2.0. Usage: make-rigb.py OUT CODEBYTE

    offset
     0  header  'RIGB', u16 version 2, u8 endianness 1, u8 flags 1 (names)   8 bytes
     8  counts  varint P = 1, varint E = 1                                    2
    10  plug 0  varint length 3, "a.x"                                        4
    14  pool    varint size 1, f32 2.0                                        5
    19  expr 0  varints output 0, (inputs 0 << 1 | no init) 0, constants 1,
                code length 1                                                 4
    23          pool index of .c[0]: 0                                        1
    24          the code byte                                                 1
                                                                             25 bytes
"""
import struct
import sys

out, code = sys.argv[1], int(sys.argv[2], 0)
name = b"a.x"
header = b"RIGB" + struct.pack("<HBB", 2, 1, 1) + bytes([1, 1])
plugs = bytes([len(name)]) + name
pool = bytes([1]) + struct.pack("<f", 2.0)
record = bytes([0, 0, 1, 1, 0, code])
data = header + plugs + pool + record
assert len(data) == 25
open(out, "wb").write(data)
