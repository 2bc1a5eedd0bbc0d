#!/usr/bin/env python3
"""fuzz/fix_crc.py IN OUT: rewrites the CRC-32C fields of a gltape trace
(file header, every chunk header and payload; format/SPEC.md) so that a fuzz
build's finding, made with checksums ignored, reaches the same code in a
release build. Used to turn crash inputs into tests/fuzz-regressions/."""
import struct
import sys


def _table():
    t = []
    for i in range(256):
        c = i
        for _ in range(8):
            c = (c >> 1) ^ 0x82F63B78 if c & 1 else c >> 1
        t.append(c)
    return t


TABLE = _table()


def crc32c(b):
    c = 0xFFFFFFFF
    for x in b:
        c = TABLE[(c ^ x) & 0xFF] ^ (c >> 8)
    return c ^ 0xFFFFFFFF


def main():
    data = bytearray(open(sys.argv[1], 'rb').read())
    if len(data) < 16 or data[:8] != b'\x89GLTAPE\n':
        sys.exit('fix_crc: not a gltape trace')
    (tlen,) = struct.unpack_from('<I', data, 12)
    end = 16 + tlen
    if end + 4 <= len(data):
        struct.pack_into('<I', data, end, crc32c(data[8:end]))
    pos = end + 4
    while pos + 32 <= len(data) and data[pos:pos + 4] == b'GTCK':
        (z,) = struct.unpack_from('<I', data, pos + 8)
        payload = data[pos + 32:pos + 32 + z]
        struct.pack_into('<I', data, pos + 24, crc32c(payload))
        struct.pack_into('<I', data, pos + 28, crc32c(data[pos:pos + 28]))
        pos += 32 + z
    open(sys.argv[2], 'wb').write(data)


if __name__ == '__main__':
    main()
