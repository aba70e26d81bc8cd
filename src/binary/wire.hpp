// SPDX-License-Identifier: MIT
// A walk over the Protobuf wire format of a payload (spec 10.4), independent of the
// generated code: it finds where each layer and cell starts (for the source map), and
// narrows down where a payload that fails to parse is malformed (spec 10.5.4).
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

#include "binary/kinds.hpp"

namespace vac::binary {

struct WireError {
    std::uint64_t offset = 0;  ///< inside the payload
    std::string path;          ///< e.g. "/layers[0]" (spec 9.2.1)
    std::string message;
};

namespace wire {

enum Type : unsigned { kVarint = 0, kFixed64 = 1, kLen = 2, kStartGroup = 3, kEndGroup = 4, kFixed32 = 5 };

/// Nesting of messages and groups a reader accepts (libprotobuf's default; spec 10.4.5).
inline constexpr int kMaxDepth = 100;

inline bool varint(const unsigned char*& p, const unsigned char* end, std::uint64_t& v) {
    v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
        if (p >= end) return false;
        unsigned char b = *p++;
        v |= static_cast<std::uint64_t>(b & 0x7F) << shift;
        if (!(b & 0x80)) return true;
    }
    return false;
}

/// A tag or a length: a varint of at most 5 bytes below 2^32 (a tag) or 2^31 (a length), as
/// Protobuf parsers read them (spec 10.4.5).
inline bool varint32(const unsigned char*& p, const unsigned char* end, std::uint64_t& v, std::uint64_t bound) {
    const unsigned char* start = p;
    if (!varint(p, end, v)) return false;
    return p - start <= 5 && v < bound;
}
inline bool tag(const unsigned char*& p, const unsigned char* end, std::uint64_t& v) {
    return varint32(p, end, v, std::uint64_t{1} << 32) && (v >> 3) != 0;
}
inline bool length(const unsigned char*& p, const unsigned char* end, std::uint64_t& n) {
    return varint32(p, end, n, std::uint64_t{1} << 31) && n <= static_cast<std::uint64_t>(end - p);
}

/// Eight bytes as a little-endian integer, in one load (the byte loop is not always folded).
inline std::uint64_t loadLittle64(const unsigned char* p) {
    std::uint64_t w;
    std::memcpy(&w, p, sizeof w);
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
    w = __builtin_bswap64(w);
#endif
    return w;
}

/// Counts the varints of a packed array; false when one is longer than 10 bytes or the
/// last one is cut. Eight bytes at a time: `run` is the number of continuation bytes (high
/// bit set) that reach the end of the bytes seen so far.
inline bool countVarints(const unsigned char* p, const unsigned char* end, std::size_t& count) {
    std::size_t n = 0;
    int run = 0;
    for (; end - p >= 8; p += 8) {
        const std::uint64_t w = loadLittle64(p);                // byte i in bits 8i..8i+7
        const std::uint64_t ends = ~w & 0x8080808080808080ull;  // bit 8i+7: byte i ends a varint
        if (ends == 0) {
            if ((run += 8) >= 10) return false;
            continue;
        }
        if (run + __builtin_ctzll(ends) / 8 >= 10) return false;
        run = __builtin_clzll(ends) / 8;
        n += static_cast<std::size_t>(((ends >> 7) * 0x0101010101010101ull) >> 56);  // bytes that end one
    }
    for (; p < end; ++p) {
        if (*p < 0x80) {
            run = 0;
            ++n;
        } else if (++run == 10) {
            return false;
        }
    }
    count = n;
    return run == 0;
}

/// Skips the rest of a group (after its start tag) up to its matching end tag. Groups are
/// not used by vac.proto, but a conforming parser skips them as unknown fields.
bool skipGroup(const unsigned char*& p, const unsigned char* end, std::uint64_t number, int depth);

void describe(WireError& err, std::uint64_t offset, const std::string& path, std::string message);

/// Calls f(field, type, valueBegin, valueEnd, tagOffset) for each field of one message
/// (`base` = offset of `bytes` in the payload). False, with `err` set, for a malformed field
/// or when f returns false.
template <class F>
bool fields(std::string_view bytes, std::uint64_t base, const char* path, WireError& err, F&& f) {
    const auto* b = reinterpret_cast<const unsigned char*>(bytes.data());
    const unsigned char* p = b;
    const unsigned char* end = b + bytes.size();
    while (p < end) {
        const std::uint64_t at = base + static_cast<std::uint64_t>(p - b);
        std::uint64_t t = 0;
        const unsigned char* tagStart = p;
        if (!varint(p, end, t) || p - tagStart > 5) {
            describe(err, at, path, "the field tag is a truncated or overlong varint");
            return false;
        }
        const std::uint64_t field = t >> 3;
        const unsigned type = static_cast<unsigned>(t & 7);
        if (field == 0 || field > 536870911) {
            describe(err, at, path, "field number " + std::to_string(field) + " is not valid");
            return false;
        }
        const unsigned char* v = p;
        std::uint64_t n = 0;
        switch (type) {
            case kVarint:
                if (!varint(p, end, n)) {
                    describe(err, at, path, "field " + std::to_string(field) + ": truncated varint");
                    return false;
                }
                break;
            case kFixed64:
            case kFixed32: {
                std::size_t size = type == kFixed64 ? 8 : 4;
                if (static_cast<std::size_t>(end - p) < size) {
                    describe(err, at, path, "field " + std::to_string(field) + ": truncated fixed-size value");
                    return false;
                }
                p += size;
                break;
            }
            case kLen: {
                const unsigned char* lengthStart = p;
                if (!varint(p, end, n) || p - lengthStart > 5 || n >= (std::uint64_t{1} << 31)) {
                    describe(err, at, path, "field " + std::to_string(field) + ": truncated or overlong length");
                    return false;
                }
                if (n > static_cast<std::uint64_t>(end - p)) {
                    describe(err, at, path,
                             "field " + std::to_string(field) + " declares " + std::to_string(n) + " bytes, but only " +
                                 std::to_string(end - p) + " are left in its message");
                    return false;
                }
                v = p;
                p += n;
                break;
            }
            case kStartGroup:
                if (!skipGroup(p, end, field, kMaxDepth)) {
                    describe(err, at, path, "field " + std::to_string(field) + ": a malformed or unterminated group");
                    return false;
                }
                break;  // f sees type 3: an unknown field whatever its number
            default:
                describe(err, at, path,
                         "field " + std::to_string(field) + " has wire type " + std::to_string(type) +
                             ", which cannot start a field");
                return false;
        }
        if (!f(field, type, v, p, at)) return false;
    }
    return true;
}

inline std::string_view view(const unsigned char* b, const unsigned char* e) {
    return std::string_view(reinterpret_cast<const char*>(b), static_cast<std::size_t>(e - b));
}

}  // namespace wire

/// Calls layer(index, bytes, offset) for each layer and cell(layer, kind, index, bytes,
/// offset) for each cell (its CellKind, and its index within its kind), with
/// payload offsets of their field tags. False, with the first problem found, when the two
/// outer levels (document, layer) are malformed or a callback returns false.
template <class L, class C>
bool walkPayload(std::string_view payload, L&& layer, C&& cell, WireError& err) {
    const auto* begin = reinterpret_cast<const unsigned char*>(payload.data());
    std::size_t layers = 0;
    return wire::fields(
        payload, 0, "", err,
        [&](std::uint64_t field, unsigned type, const unsigned char* b, const unsigned char* e, std::uint64_t at) {
            if (field != 4 || type != wire::kLen) return true;  // Document.layers
            std::size_t li = layers++;
            if (!layer(li, wire::view(b, e), at)) return false;
            PerKind<std::size_t> counts;
            std::string path = "/layers[" + std::to_string(li) + "]";
            return wire::fields(wire::view(b, e), static_cast<std::uint64_t>(b - begin), path.c_str(), err,
                                [&](std::uint64_t f, unsigned t, const unsigned char* cb, const unsigned char* ce,
                                    std::uint64_t cellAt) {
                                    if (t != wire::kLen || !isCellField(f)) return true;
                                    const CellKind kind = kindOfField(f);
                                    return cell(li, kind, counts[kind]++, wire::view(cb, ce), cellAt);
                                });
        });
}

}  // namespace vac::binary
