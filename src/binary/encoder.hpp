// SPDX-License-Identifier: MIT
// Protobuf wire bytes written directly into a string (spec 10.4, 10.5.6): varints of the
// fewest bytes, fields as the caller orders them, proto3 defaults left out by the *Field
// helpers, and a message's length fixed up when it ends.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "binary/wire.hpp"
#include "vac/document.hpp"

namespace vac::binary {

inline std::size_t varintBytes(std::uint64_t v) {
    return static_cast<std::size_t>(64 - __builtin_clzll(v | 1) + 6) / 7;
}

inline char* putVarint(char* p, std::uint64_t v) {
    while (v >= 0x80) {
        *p++ = static_cast<char>(v | 0x80);
        v >>= 7;
    }
    *p++ = static_cast<char>(v);
    return p;
}

/// putVarint for a run of many varints: one or two bytes (most deltas) without a loop. It may
/// write one byte past the varint: the caller's room must have it.
inline char* putVarintPadded(char* p, std::uint64_t v) {
    if (v >= 0x4000) return putVarint(p, v);
    const bool two = v >= 0x80;
    p[0] = static_cast<char>(v | (two ? 0x80u : 0u));
    p[1] = static_cast<char>(v >> 7);
    return p + 1 + two;
}

class Encoder {
public:
    /// Appends to `out` from byte `at` (what is before stays); finish() trims it.
    Encoder(std::string& out, std::size_t at) : out_(out), n_(at) {}

    std::size_t size() const { return n_; }
    std::string_view view() const { return std::string_view(out_.data(), n_); }
    void clear() { n_ = 0; }
    void finish() { out_.resize(n_); }

    /// Room for k more bytes; the pointer is valid until the next call.
    char* room(std::size_t k) {
        if (out_.size() - n_ < k) grow(k);
        return &out_[n_];
    }
    void advance(char* p) { n_ = static_cast<std::size_t>(p - out_.data()); }

    void varint(std::uint64_t v) { advance(putVarint(room(10), v)); }
    void tag(std::uint32_t field, unsigned type) { varint((std::uint64_t{field} << 3) | type); }

    /// A varint field (uint32, uint64, bool), left out when 0 (proto3), except in a oneof:
    /// the caller decides there.
    void varintField(std::uint32_t field, std::uint64_t v) {
        if (!v) return;
        char* p = putVarint(room(20), (std::uint64_t{field} << 3) | wire::kVarint);
        advance(putVarint(p, v));
    }
    /// A varint field written whatever its value (the member set of a oneof).
    void varintAlways(std::uint32_t field, std::uint64_t v) {
        char* p = putVarint(room(20), (std::uint64_t{field} << 3) | wire::kVarint);
        advance(putVarint(p, v));
    }
    /// An enum: a signed 32-bit value, sign-extended to 64 bits on the wire.
    void enumField(std::uint32_t field, int v) {
        varintField(field, static_cast<std::uint64_t>(static_cast<std::int64_t>(v)));
    }
    /// A oneof's double member: always written.
    void doubleField(std::uint32_t field, double v) {
        char* p = putVarint(room(20), (std::uint64_t{field} << 3) | wire::kFixed64);
        advance(putDouble(p, v));
    }
    /// A singular bytes field, left out when empty.
    void bytesField(std::uint32_t field, std::string_view s) {
        if (!s.empty()) bytesElement(field, s);
    }
    /// One element of a repeated bytes field: always written.
    void bytesElement(std::uint32_t field, std::string_view s) {
        char* p = putVarint(room(20 + s.size()), (std::uint64_t{field} << 3) | wire::kLen);
        p = putVarint(p, s.size());
        if (!s.empty()) std::memcpy(p, s.data(), s.size());
        advance(p + s.size());
    }
    /// Bytes as they are, with no tag (encoded elsewhere).
    void bytes(std::string_view s) {
        if (s.empty()) return;
        char* p = room(s.size());
        std::memcpy(p, s.data(), s.size());
        advance(p + s.size());
    }
    /// Ready-made packed bytes (a packed field's content), left out when empty.
    void lengthField(std::uint32_t field, std::string_view s) { bytesField(field, s); }

    /// A packed repeated varint field of map(x) for x in [b, e), left out when empty.
    template <class It, class F>
    void packedVarints(std::uint32_t field, It b, It e, F map) {
        if (b == e) return;
        std::size_t len = 0;
        for (It i = b; i != e; ++i) len += varintBytes(static_cast<std::uint64_t>(map(*i)));
        char* p = putVarint(room(20 + len), (std::uint64_t{field} << 3) | wire::kLen);
        p = putVarint(p, len);
        for (It i = b; i != e; ++i) p = putVarint(p, static_cast<std::uint64_t>(map(*i)));
        advance(p);
    }
    /// A packed repeated double field of every `stride`-th value of v[0, n), left out when n = 0.
    void packedDoubles(std::uint32_t field, const double* v, std::size_t n, std::size_t stride) {
        if (!n) return;
        char* p = putVarint(room(20 + 8 * n), (std::uint64_t{field} << 3) | wire::kLen);
        p = putVarint(p, 8 * n);
        for (std::size_t i = 0; i < n; ++i) p = putDouble(p, v[i * stride]);
        advance(p);
    }

    /// Starts a message field: its tag and a one-byte length that end() fixes.
    std::size_t begin(std::uint32_t field) {
        char* p = putVarint(room(16), (std::uint64_t{field} << 3) | wire::kLen);
        *p++ = 0;
        advance(p);
        return n_;
    }
    /// Ends the message begun at `start` (begin's result): a length of more than one byte
    /// moves the message's bytes up to make room for it.
    void end(std::size_t start) {
        const std::size_t len = n_ - start;
        if (len < 0x80) {
            out_[start - 1] = static_cast<char>(len);
            return;
        }
        const std::size_t extra = varintBytes(len) - 1;
        room(extra);
        std::memmove(&out_[start + extra], &out_[start], len);
        putVarint(&out_[start - 1], len);
        n_ += extra;
    }

private:
    // The string's size follows the writing a step at a time within its capacity (which the
    // caller may reserve generously up front): a resize zero-fills, so fresh pages are touched
    // only shortly before they are written, and a reservation is never copied.
    void grow(std::size_t k) {
        constexpr std::size_t kStep = std::size_t{1} << 20;
        const std::size_t want = n_ + k;
        if (want > out_.capacity()) out_.reserve(std::max(2 * out_.capacity(), want + kStep));
        out_.resize(std::min(out_.capacity(), std::max(want, out_.size() + kStep)));
    }
    static char* putDouble(char* p, double v) {
        wire::storeLittle(p, wire::bitsOf(v), 8);
        return p + 8;
    }
    std::string& out_;
    std::size_t n_;
};

/// For each kind slot (kCellKinds order), the cells [from, to) of its array.
struct CellRange {
    std::size_t from[6] = {0, 0, 0, 0, 0, 0};
    std::size_t to[6] = {0, 0, 0, 0, 0, 0};
};

/// Where a chunk's bytes landed, as offsets of the encoder's string.
struct EncodedChunk {
    std::size_t begin = 0, end = 0;
};

/// The parts of the payload, for writers that place an index between them (encode.cpp).
void encodeDocumentHead(Encoder& e, const Document& doc);
/// One Layer field; with `chunks`, its cells in those ranges (each closed by its curve
/// deltas), their places appended to `placed`. Without chunks, its cells are encoded by the
/// threads WriteOptions::threads = `threads` asks for (the bytes do not depend on how many). False (with a
/// message) for a model the format cannot express.
bool encodeLayer(Encoder& e, const Layer& l, const std::vector<CellRange>* chunks, std::vector<EncodedChunk>* placed,
                 std::string& error, unsigned threads);
void encodeDocumentTail(Encoder& e, const Document& doc);

}  // namespace vac::binary
