#!/usr/bin/env python3
"""Regenerates conformance/binary/invalid/ and manifest.json (spec 10.2-10.5).

Each file breaks exactly one rule of the binary container or payload. The valid base is
conformance/valid/key-cells.vac converted with `vac-convert --to binary` (its path is the
first argument), so that everything else in each file is well-formed.
usage: make_invalid.py BASE.vacb
"""
import json
import os
import struct
import sys
import zlib

HERE = os.path.dirname(os.path.abspath(__file__))
MAGIC = b"\x89VAC\r\n\x1a\n"


def header(payload_len, stored, major=1, minor=0, flags=0, compression=0, crc=None, stored_len=None):
    if crc is None:
        crc = zlib.crc32(stored) & 0xFFFFFFFF
    if stored_len is None:
        stored_len = len(stored)
    return MAGIC + struct.pack("<HHIIIQQ", major, minor, flags, compression, crc, stored_len, payload_len)


def container(payload, **kw):
    return header(len(payload), payload, **kw) + payload


def zcontainer(payload, level=9, declared=None, stored=None, **kw):
    data = zlib.compress(payload, level) if stored is None else stored
    return header(len(payload) if declared is None else declared, data, compression=1, **kw) + data


# --- a tiny Protobuf encoder for hand-made payloads -----------------------------------
def varint(n):
    out = bytearray()
    while True:
        b = n & 0x7F
        n >>= 7
        if n:
            out.append(b | 0x80)
        else:
            out.append(b)
            return bytes(out)


def field_varint(num, v):
    return varint(num << 3) + varint(v)


def field_len(num, data):
    return varint(num << 3 | 2) + varint(len(data)) + data


def packed(num, values, zigzag=False):
    body = b"".join(varint(((v << 1) ^ (v >> 63)) & (2**64 - 1) if zigzag else v) for v in values)
    return field_len(num, body)


def numbers(scale=0, order=0, kept=0):
    """A decimal Numbers (spec 10.4.2); its deltas are in the layer's curve_deltas."""
    return ((field_varint(1, scale) if scale else b"") + (field_varint(4, order) if order else b"") +
            (field_varint(6, kept) if kept else b""))


def key_edge(samples, curve_x=b"", curve_y=b"", curve_w=b"", id_=1):
    return (field_varint(1, id_) + field_varint(4, 1) + field_len(7, curve_x) + field_len(8, curve_y) +
            field_len(9, curve_w) + field_varint(12, samples))


def layer_with_edge(edge, deltas):
    return field_len(5, edge) + packed(10, [1]) + packed(12, deltas, zigzag=True)


def document(*layers):
    return b"".join(field_len(4, l) for l in layers)


def main():
    base = open(sys.argv[1], "rb").read()
    assert base[:8] == MAGIC
    payload = base[40:]
    entries = []

    def emit(code, name, data, exit_status, what):
        d = os.path.join(HERE, "invalid", code)
        os.makedirs(d, exist_ok=True)
        with open(os.path.join(d, name), "wb") as f:
            f.write(data)
        entries.append({"file": "invalid/%s/%s" % (code, name), "code": code, "exit": exit_status,
                        "description": what})

    emit("BAD_MAGIC", "crlf-to-lf.vacb", base.replace(b"\r\n", b"\n"), 2,
         "a text-mode transfer turned CR LF into LF, also inside the signature")
    emit("BAD_MAGIC", "last-byte-zero.vacb", base[:7] + b"\x00" + base[8:], 2, "the signature's last byte is 00, not 0A")
    emit("TRUNCATED", "inside-signature.vacb", base[:5], 2, "the file ends inside the 8-byte signature")
    emit("TRUNCATED", "inside-header.vacb", base[:23], 2, "the file ends inside the 40-byte header")
    big = document(*[layer_with_edge(key_edge(3, id_=i + 1), [i, 1, 1, 0, 1, 1, 2, 0, 0]) for i in range(50)])
    z = zlib.compress(big, 9)
    emit("TRUNCATED", "zlib-stream-cut.vacb", zcontainer(big, stored=z[: len(z) // 2]), 2,
         "the zlib stream is cut in the middle (header lengths and CRC-32 match the cut stream)")
    emit("UNKNOWN_FLAG", "flag-bit-0.vacb", container(payload, flags=1), 2, "feature flag bit 0 is set")
    emit("UNKNOWN_FLAG", "flag-bit-31.vacb", container(payload, flags=0x80000000), 2, "feature flag bit 31 is set")
    emit("UNKNOWN_COMPRESSION", "method-2.vacb", container(payload, compression=2), 2, "compression method 2")
    emit("UNSUPPORTED_VERSION", "major-2.vacb", container(payload, major=2), 2, "format version 2.0")
    emit("LENGTH_BEYOND_FILE", "payload-cut.vacb", base[:-7], 2,
         "the file is cut 7 bytes before the end of the payload the header declares")
    emit("LENGTH_BEYOND_FILE", "huge-length.vacb",
         header(2**40, payload, stored_len=2**40) + payload, 2, "the header declares a 1 TiB payload")
    flipped = bytearray(base)
    flipped[60] ^= 0x01
    emit("BAD_CHECKSUM", "flipped-bit.vacb", bytes(flipped), 2, "one bit of the payload flipped")
    emit("BAD_CHECKSUM", "zero-crc.vacb", container(payload, crc=0), 2, "the CRC-32 field is zero")
    bad = bytearray(z)
    for i in range(4, min(len(bad), 40)):
        bad[i] ^= 0x5A
    emit("BAD_COMPRESSED_DATA", "corrupt-stream.vacb", zcontainer(big, stored=bytes(bad)), 2,
         "the zlib stream's data is scrambled (CRC-32 matches the scrambled bytes)")
    emit("BAD_COMPRESSED_DATA", "longer-than-declared.vacb", zcontainer(big, declared=100), 2,
         "the zlib stream inflates to more bytes than the header declares")
    emit("BAD_COMPRESSED_DATA", "plain-lengths-differ.vacb", header(len(payload) + 1, payload) + payload, 2,
         "an uncompressed payload whose two header lengths differ")
    zeros = bytes(64 << 20)
    bomb = zlib.compress(zeros, 9)
    assert len(zeros) > 1000 * len(bomb)
    emit("LIMIT_DECOMPRESSED", "ratio-bomb.vacb", zcontainer(zeros, stored=bomb), 2,
         "64 MiB of zeros deflated %d:1, beyond the ratio limit of 1000" % (len(zeros) // len(bomb)))
    small = zlib.compress(b"\x00" * 1000, 9)
    emit("LIMIT_DECOMPRESSED", "beyond-max-bytes.vacb",
         header(5 << 30, small, compression=1) + small, 2, "the header declares 5 GiB of uncompressed payload")
    emit("BAD_PAYLOAD", "garbage.vacb", container(b"\xff\xff\xff\xff"), 2,
         "the payload is not a Protobuf message")
    cut_cell = document(field_len(5, b"\x3a\x05\x10\x02"))  # key_edges[0].curve_x declares 5 bytes, has 2
    emit("BAD_PAYLOAD", "cell-length-beyond.vacb", container(cut_cell), 2,
         "a field inside layers[0].key_edges[0] declares more bytes than its message holds")
    wire7 = document(b"\x0f\x00")  # a tag of field 1 with wire type 7
    emit("BAD_PAYLOAD", "wire-type-7.vacb", container(wire7), 2, "layers[0] holds a field with wire type 7")
    emit("LIMIT_LAYERS", "10001-layers.vacb", container(document(*([b""] * 10001))), 2,
         "10001 empty layers, beyond the limit of 10000")
    emit("TRAILING_BYTES", "junk-after-payload.vacb", base + b"junk", 1, "4 bytes follow the payload")
    scale = document(layer_with_edge(key_edge(1, numbers(scale=30)), [1, 1, 1]))
    emit("BAD_FIELD", "decimal-scale-30.vacb", container(scale), 1, "a curve sequence with decimal scale 30 (at most 22)")
    short = document(layer_with_edge(key_edge(2), [1, 2, 1, 1]))
    emit("BAD_FIELD", "curve-deltas-short.vacb", container(short), 1,
         "a curve of 2 samples needs 6 deltas; the layer's curve_deltas holds 4")
    over = document(layer_with_edge(key_edge(1), [1, 1, 1, 5]))
    emit("BAD_FIELD", "curve-deltas-left-over.vacb", container(over), 1,
         "the layer's curve_deltas holds one delta more than its curves take")
    kept = document(layer_with_edge(key_edge(2, numbers(kept=2)), [1, 2, 1, 1, 1, 1]))
    emit("BAD_FIELD", "kept-not-below-samples.vacb", container(kept), 1,
         "curve_x keeps 2 deltas of a 2-sample curve (kept must be below samples)")
    ratio = document(layer_with_edge(key_edge(100, numbers(kept=1), numbers(kept=1), numbers(kept=1)), [1, 1, 1]))
    emit("BAD_FIELD", "samples-beyond-ratio.vacb", container(ratio), 1,
         "100 samples from 3 deltas: more than 4 per delta present, plus 4 (spec 10.4.2)")

    entries.sort(key=lambda e: e["file"])
    with open(os.path.join(HERE, "manifest.json"), "w") as f:
        f.write("{\n  \"spec\": \"spec/binary.md\",\n  \"files\": [\n")
        f.write(",\n".join("    " + json.dumps(e) for e in entries))
        f.write("\n  ]\n}\n")


if __name__ == "__main__":
    main()
