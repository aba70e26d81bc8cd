// SPDX-License-Identifier: MIT
// The one walker of the Protobuf wire format (spec 10.4.5), independent of any generated
// code. `next` reads one field and says which fault of rule 6 stops it, if any; on it are
// built `fields` (a message's fields, with the text of a fault), the views of the direct
// decoder (view.hpp), the well-formedness of each message of vac.proto from its schema and
// the first pass over a payload (check.cpp), and the narrowing down of a malformed payload
// (spec 10.5.4). What a field holds (a sub-message, a packed array, opaque bytes) is the
// schema's business, not the walker's.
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

/// Nesting levels in a Document, which is at level 0: a message at level L leaves its groups
/// a budget of kMaxDepth - L (spec 10.4.5 rule 6).
inline constexpr int kLayerLevel = 1;
inline constexpr int kCellLevel = 2;

/// A varint of at most 10 bytes (bits beyond 64 are dropped, as Protobuf parsers do).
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

/// Eight bytes as a little-endian integer, in one load (the byte loop is not always folded).
inline std::uint64_t loadLittle64(const unsigned char* p) {
    std::uint64_t w;
    std::memcpy(&w, p, sizeof w);
#if defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_BIG_ENDIAN__
    w = __builtin_bswap64(w);
#endif
    return w;
}

/// Four bytes as a little-endian integer.
inline std::uint32_t loadLittle32(const unsigned char* p) {
    return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
           static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

/// The n low bytes of v at p, little-endian.
inline void storeLittle(char* p, std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) p[i] = static_cast<char>(v >> (8 * i) & 0xFF);
}

/// A double's IEEE 754 bits, and the double of such bits.
inline std::uint64_t bitsOf(double v) {
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    return bits;
}
inline double asDouble(std::uint64_t bits) {
    double d;
    std::memcpy(&d, &bits, sizeof d);
    return d;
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

using Byte = unsigned char;

/// Bytes of the payload (a message, a packed array, a value).
struct Span {
    const Byte* b = nullptr;
    const Byte* e = nullptr;
    std::size_t size() const { return static_cast<std::size_t>(e - b); }
    std::string_view str() const {
        return std::string_view(reinterpret_cast<const char*>(b), static_cast<std::size_t>(e - b));
    }
};

/// One field as the walker meets it.
struct Field {
    std::uint32_t number = 0;
    unsigned type = 0;
    std::uint64_t value = 0;  // a varint's value; a length that runs past its message (Fault::PastEnd)
    Span bytes;               // the value's bytes: a length-delimited field's content, a group's body
};

/// Why the bytes at a field's tag are not a well-formed field (spec 10.4.5 rule 6).
enum class Fault : unsigned char {
    None,
    Tag,          // the tag is a truncated varint or longer than 5 bytes
    FieldNumber,  // the tag is 2^32 or more, or names field 0
    Varint,       // a varint value is truncated or longer than 10 bytes
    Fixed,        // a fixed-size value is cut short
    Length,       // a length is truncated, longer than 5 bytes or 2^31 or more
    PastEnd,      // a length runs past its message
    Group,        // a group is malformed, unterminated or nested too deep
    WireType      // wire type 4 outside a group, 6 or 7
};

/// Skips the rest of a group (after its start tag) up to its matching end tag, within the
/// nesting budget `depth`. Groups are not used by vac.proto, but a conforming parser skips them
/// as unknown fields (out of line: the rare case, and it keeps `next` a leaf).
Fault skipGroup(const Byte*& p, const Byte* end, std::uint32_t number, int depth);

/// The one walker of the wire format: reads the field that starts at p (p < end) into x and
/// moves p past it. `depth` is what is left of the nesting budget (kMaxDepth for a message
/// parsed on its own, one less at each level below): a group takes one level. On a fault p
/// is left inside the field, and x holds what was read of it.
inline Fault next(const Byte*& p, const Byte* end, Field& x, int depth) {
    const Byte* start = p;
    std::uint64_t t = 0;
    if (!varint(p, end, t) || p - start > 5) return Fault::Tag;
    x.number = static_cast<std::uint32_t>(t >> 3);
    x.type = static_cast<unsigned>(t & 7);
    if (x.number == 0 || (t >> 32) != 0) return Fault::FieldNumber;
    const Byte* v = p;
    switch (x.type) {
        case kVarint:
            if (!varint(p, end, x.value)) return Fault::Varint;
            break;
        case kFixed64:
        case kFixed32: {
            const std::size_t size = x.type == kFixed64 ? 8 : 4;
            if (static_cast<std::size_t>(end - p) < size) return Fault::Fixed;
            p += size;
            break;
        }
        case kLen: {
            if (!varint(p, end, x.value) || p - v > 5 || x.value >= (std::uint64_t{1} << 31)) return Fault::Length;
            v = p;
            if (x.value > static_cast<std::uint64_t>(end - p)) {
                x.bytes = Span{p, end};
                return Fault::PastEnd;
            }
            p += x.value;
            break;
        }
        case kStartGroup: {
            const Fault f = skipGroup(p, end, x.number, depth);
            if (f != Fault::None) return f;
            break;
        }
        default: return Fault::WireType;
    }
    x.bytes = Span{v, p};
    return Fault::None;
}

/// The content of the length-delimited field whose tag is at p, a field that a walk already
/// found well-formed (a cell at its source-map offset); empty if it is not one after all.
inline Span valueAt(const Byte* p, const Byte* end) {
    std::uint64_t t = 0, n = 0;
    if (!varint(p, end, t) || !varint(p, end, n) || n > static_cast<std::uint64_t>(end - p)) return Span{p, p};
    return Span{p, p + n};
}

void describe(WireError& err, std::uint64_t offset, const std::string& path, std::string message);

/// The text of a fault of the field whose tag is at `x` (spec 10.5.4).
std::string faultMessage(Fault f, const Field& x);

/// Calls f(field, type, valueBegin, valueEnd, tagOffset) for each field of one message
/// (`base` = offset of `bytes` in the payload) at nesting `level` of the document. False,
/// with `err` set, for a malformed field or when f returns false. Level 0 (the whole budget)
/// also suits a walk that only finds fields whose bytes are judged at their level elsewhere.
template <class F>
bool fields(std::string_view bytes, std::uint64_t base, const char* path, WireError& err, F&& f, int level = 0) {
    const auto* b = reinterpret_cast<const Byte*>(bytes.data());
    const Byte* p = b;
    const Byte* end = b + bytes.size();
    while (p < end) {
        const std::uint64_t at = base + static_cast<std::uint64_t>(p - b);
        Field x;
        const Fault fault = next(p, end, x, kMaxDepth - level);
        if (fault != Fault::None) {
            describe(err, at, path, faultMessage(fault, x));
            return false;
        }
        if (!f(std::uint64_t{x.number}, x.type, x.bytes.b, x.bytes.e, at)) return false;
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
            return wire::fields(
                wire::view(b, e), static_cast<std::uint64_t>(b - begin), path.c_str(), err,
                [&](std::uint64_t f, unsigned t, const unsigned char* cb, const unsigned char* ce,
                    std::uint64_t cellAt) {
                    if (t != wire::kLen || !isCellField(f)) return true;
                    const CellKind kind = kindOfField(f);
                    return cell(li, kind, counts[kind]++, wire::view(cb, ce), cellAt);
                },
                wire::kLayerLevel);
        });
}

}  // namespace vac::binary
