"""Writes a one-plug, one-expression .rigb (format version 3) by hand, following docs/bytecode.md:
plug "a.x", expression a.x = <code byte> with one constant 2.0. Usage: make-rigb.py OUT CODEBYTE

    offset
     0  header  'RIGB', u16 version 3, u8 endianness 1, u8 flags 1 (names),
                u32 file size 37, u32 CRC-32C of every other byte,
                u8[4] convention 1 1 1 1 (degrees, centimetres, seconds, long names)  20 bytes
    20  counts  varint P = 1, varint E = 1                                    2
    22  plug 0  varint length 3, "a.x"                                        4
    26  pool    varint size 1, f32 2.0                                        5
    31  expr 0  varints output 0, (inputs 0 << 1 | no init) 0, constants 1,
                code length 1                                                 4
    35          pool index of .c[0]: 0                                        1
    36          the code byte                                                 1
                                                                             37 bytes
The checksum is computed by test/support/crc32c.py (bit by bit, independent of rigc).
"""
import os
import struct
import sys

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "..", "support"))
from crc32c import sealed  # noqa: E402

out, code = sys.argv[1], int(sys.argv[2], 0)
name = b"a.x"
header = b"RIGB" + struct.pack("<HBBII", 3, 1, 1, 0, 0) + bytes([1, 1, 1, 1]) + bytes([1, 1])
plugs = bytes([len(name)]) + name
pool = bytes([1]) + struct.pack("<f", 2.0)
record = bytes([0, 0, 1, 1, 0, code])
data = sealed(header + plugs + pool + record)
assert len(data) == 37
open(out, "wb").write(data)
