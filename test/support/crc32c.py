"""CRC-32C for the lit tests, written from the definition (RFC 3720 B.4: the Castagnoli
polynomial, reflected 0x82F63B78, initial value and final xor 0xFFFFFFFF), one bit at a time,
sharing nothing with rigc's table-driven rigc::format::crc32c. A .rigb and a .rigc both keep
their u32 file size at byte 8 and the CRC-32C of every other byte at byte 12
(docs/bytecode.md, docs/rig-format.md).

    crc32c.py vectors          check the published vectors, print "ok"
    crc32c.py show FILE        print "size S stored 0x... computed 0x..." for a file
    crc32c.py seal FILE        set FILE's size and checksum fields, as the writers do
    crc32c.py set FILE AT HEX  replace the bytes at offset AT by HEX (e.g. 02), then seal
"""
import struct
import sys


def crc32c(data: bytes) -> int:
    crc = 0xFFFFFFFF
    for byte in data:
        crc ^= byte
        for _ in range(8):
            crc = (crc >> 1) ^ (0x82F63B78 if crc & 1 else 0)
    return crc ^ 0xFFFFFFFF


def file_checksum(data: bytes) -> int:
    return crc32c(data[:12] + data[16:])


def sealed(data: bytes) -> bytes:
    data = bytearray(data)
    data[8:12] = struct.pack("<I", len(data))
    data[12:16] = struct.pack("<I", file_checksum(bytes(data)))
    return bytes(data)


def main(argv):
    if argv[1] == "vectors":
        assert crc32c(b"123456789") == 0xE3069283
        assert crc32c(bytes(32)) == 0x8A9136AA
        assert crc32c(b"\xff" * 32) == 0x62A8AB43
        assert crc32c(bytes(range(32))) == 0x46DD794E
        assert crc32c(bytes(range(31, -1, -1))) == 0x113FDB5C
        print("ok")
    elif argv[1] == "show":
        data = open(argv[2], "rb").read()
        print("size %d stored 0x%08x computed 0x%08x"
              % (len(data), struct.unpack("<I", data[12:16])[0], file_checksum(data)))
    elif argv[1] == "seal":
        data = open(argv[2], "rb").read()
        open(argv[2], "wb").write(sealed(data))
    elif argv[1] == "set":
        data = bytearray(open(argv[2], "rb").read())
        at, new = int(argv[3], 0), bytes.fromhex(argv[4])
        data[at:at + len(new)] = new
        open(argv[2], "wb").write(sealed(bytes(data)))
    else:
        sys.exit("usage: crc32c.py vectors | show FILE | seal FILE | set FILE AT HEX")


if __name__ == "__main__":
    main(sys.argv)
