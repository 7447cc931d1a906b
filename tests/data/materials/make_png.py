#!/usr/bin/env python3
"""Writes 'checker 4x4.png' (a 4 x 4 RGB checker, 2 x 2 squares) beside
this script: the texture of the box fixture (the space in the name is on
purpose). Run again to regenerate it; the output is deterministic."""
import os
import struct
import zlib


def chunk(kind, data):
    body = kind + data
    return struct.pack('>I', len(data)) + body + struct.pack('>I', zlib.crc32(body) & 0xffffffff)


def png(width, height, pixel):
    rows = b''.join(b'\0' + b''.join(bytes(pixel(x, y)) for x in range(width)) for y in range(height))
    header = struct.pack('>IIBBBBB', width, height, 8, 2, 0, 0, 0)  # 8-bit RGB
    return (b'\x89PNG\r\n\x1a\n' + chunk(b'IHDR', header) + chunk(b'IDAT', zlib.compress(rows, 9)) +
            chunk(b'IEND', b''))


def checker(x, y):
    return (230, 180, 40) if ((x // 2) + (y // 2)) % 2 == 0 else (40, 60, 200)


if __name__ == '__main__':
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), 'checker 4x4.png')
    with open(out, 'wb') as f:
        f.write(png(4, 4, checker))
