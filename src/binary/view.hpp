// SPDX-License-Identifier: MIT
// Views of the payload's messages straight on the wire bytes (spec 10.4): what the direct
// decoder (decode.cpp) reads instead of generated Protobuf messages. A view is filled by one
// walk over a message's fields and allocates nothing: sub-messages and packed arrays stay
// spans of the payload. The payload is known to be well-formed (check.cpp) before any view
// is built; the walks still never read outside their span.
//
// Protobuf's rules, as a conforming parser applies them (spec 10.4.5): the last value of a
// singular scalar wins (for a oneof, the last member seen); a repeated scalar accepts packed
// and unpacked elements, mixed; a singular sub-message that occurs more than once is the
// merge of its occurrences, which is the message their concatenated bytes make; a field of
// an unknown number or of an unexpected wire type is unknown.
#pragma once

#include <cstdint>
#include <cstring>
#include <string_view>
#include <vector>

#include "binary/kinds.hpp"
#include "binary/wire.hpp"

namespace vac::binary::view {

using Byte = wire::Byte;
using Span = wire::Span;
using Field = wire::Field;  ///< one field as the walk meets it (groups: type 3)

/// A message: the concatenation of its occurrences. A singular sub-message is found again
/// by its field numbers from the enclosing repeated element or the document (`root`), so that
/// a merged one (count > 1) needs no storage of its own.
struct Msg {
    Span first;  // the first occurrence
    std::uint32_t count = 0;
    int level = 0;  // its nesting level in the document (wire::kLayerLevel, ...)
    Span root;
    std::uint32_t path[3] = {0, 0, 0};  // vac.proto nests singular messages 2 deep
    int depth = 0;                      // below root
    bool present() const { return count > 0; }
    static Msg of(Span s, int level) {
        Msg m;
        m.first = m.root = s;
        m.count = 1;
        m.level = level;
        return m;
    }
    template <class F>
    void each(F&& f) const;
};

/// Calls f(Field) for each field of a span, a message at nesting `level` of the document
/// (its groups get what is left of the budget). False when the span is not a well-formed
/// message there (the walk stops there).
template <class F>
bool eachField(Span s, int level, F&& f) {
    const int budget = wire::kMaxDepth - level;
    const Byte* p = s.b;
    while (p < s.e) {
        Field x;
        if (wire::next(p, s.e, x, budget) != wire::Fault::None) return false;
        f(x);
    }
    return true;
}
template <class F>
bool eachField(const Msg& m, F&& f) {
    bool ok = true;
    m.each([&](Span s) { ok = eachField(s, m.level, f) && ok; });
    return ok;
}

template <class F>
void Msg::each(F&& f) const {
    if (count == 0) return;
    if (count == 1) return f(first);
    // Merged: every occurrence, found again from the root along the path.
    auto down = [&](auto&& self, Span s, int below) -> void {
        if (below == depth) return f(s);
        eachField(s, level - depth + below, [&](const Field& x) {
            if (x.number == path[below] && x.type == wire::kLen) self(self, x.bytes, below + 1);
        });
    };
    down(down, root, 0);
}

inline std::uint64_t load64(const Byte* p) { return wire::loadLittle64(p); }  // little-endian on every host
using wire::asDouble;
inline double fixed64(const Byte* p) { return asDouble(load64(p)); }

/// Unknown fields of a message, in wire order (the first 8 numbers are named).
struct Unknown {
    std::uint32_t numbers[8] = {};
    int count = 0;
    void add(std::uint32_t n) {
        if (count < 8) numbers[count] = n;
        ++count;
    }
};

/// A repeated scalar field: its element count, and the field to find its elements again.
/// Elements are varints (`fixed` false) or 8-byte values.
struct Repeated {
    Repeated(std::uint32_t n, bool isFixed) : number(n), fixed(isFixed) {}
    std::uint32_t number = 0;
    bool fixed = false;
    std::size_t count = 0;
    int chunks = 0;
    Span only;  // the packed bytes when the field is one packed chunk (the common case)

    /// Takes x when it belongs to this field; false (unknown) for a wrong wire type.
    bool malformed = false;  // a packed chunk that is not whole elements

    bool take(const Field& x) {
        const unsigned elem = fixed ? wire::kFixed64 : wire::kVarint;
        if (x.type == wire::kLen) {
            std::size_t n = 0;
            if (fixed) {
                n = x.bytes.size() / 8;
                malformed = malformed || x.bytes.size() % 8 != 0;
            } else {
                malformed = malformed || !wire::countVarints(x.bytes.b, x.bytes.e, n);
            }
            count += n;
            if (++chunks == 1) only = x.bytes;
            return true;
        }
        if (x.type != elem) return false;
        ++count;
        chunks += 2;  // never the packed fast path
        return true;
    }
};

/// Calls f(uint64 bits) for each element of r, in order. `owner` is the message holding r.
template <class F>
void elements(const Msg& owner, const Repeated& r, F&& f) {
    auto packed = [&](Span s) {
        const Byte* p = s.b;
        if (r.fixed) {
            for (; s.e - p >= 8; p += 8) f(load64(p));
            return;
        }
        std::uint64_t v = 0;
        while (p < s.e && wire::varint(p, s.e, v)) f(v);
    };
    if (r.chunks == 1) return packed(r.only);
    if (r.chunks == 0) return;
    eachField(owner, [&](const Field& x) {
        if (x.number != r.number) return;
        if (x.type == wire::kLen) packed(x.bytes);
        else if (!r.fixed && x.type == wire::kVarint) f(x.value);
        else if (r.fixed && x.type == wire::kFixed64) f(load64(x.bytes.b));
    });
}

/// Calls f(Span) for each occurrence of the length-delimited field `number` of `owner`.
template <class F>
void occurrences(const Msg& owner, std::uint32_t number, F&& f) {
    eachField(owner, [&](const Field& x) {
        if (x.number == number && x.type == wire::kLen) f(x.bytes);
    });
}

/// A double scalar's oneof of a decimal code and raw bits (spec 10.4.1).
struct Scalar {
    bool hasDec = false, hasRaw = false;
    std::uint64_t dec = 0;
    double raw = 0.0;
    /// x is the `_dec` member when `decField`, else the `_raw` member; false: wrong wire type.
    bool take(const Field& x, bool decField) {
        if (decField) {
            if (x.type != wire::kVarint) return false;
            hasDec = true;
            hasRaw = false;
            dec = x.value;
            raw = 0.0;
        } else {
            if (x.type != wire::kFixed64) return false;
            hasRaw = true;
            hasDec = false;
            raw = fixed64(x.bytes.b);
            dec = 0;
        }
        return true;
    }
};

// Typed accessors that count a wrong wire type as unknown.
inline bool u32(const Field& x, std::uint32_t& out) {
    if (x.type != wire::kVarint) return false;
    out = static_cast<std::uint32_t>(x.value);
    return true;
}
inline bool u64(const Field& x, std::uint64_t& out) {
    if (x.type != wire::kVarint) return false;
    out = x.value;
    return true;
}
inline bool i32(const Field& x, int& out) {
    if (x.type != wire::kVarint) return false;
    out = static_cast<std::int32_t>(static_cast<std::uint32_t>(x.value));
    return true;
}
inline bool flag(const Field& x, bool& out) {
    if (x.type != wire::kVarint) return false;
    out = x.value != 0;
    return true;
}
inline bool bytes(const Field& x, Span& out) {
    if (x.type != wire::kLen) return false;
    out = x.bytes;
    return true;
}
/// x is an occurrence of the singular sub-message `out` of message `parent`.
inline bool sub(const Field& x, Msg& out, const Msg& parent) {
    if (x.type != wire::kLen) return false;
    if (parent.depth >= 3) return false;
    if (out.count++ == 0) {
        out.first = x.bytes;
        out.root = parent.root;
        out.level = parent.level + 1;
        out.depth = parent.depth + 1;
        for (int i = 0; i < parent.depth; ++i) out.path[i] = parent.path[i];
        out.path[parent.depth] = x.number;
    }
    return true;
}
inline bool count(const Field& x, std::size_t& n) {
    if (x.type != wire::kLen) return false;
    ++n;
    return true;
}

// --- the messages of vac.proto -------------------------------------------------------------

struct Numbers {
    Msg self;
    bool ok = true;  // well-formed
    std::uint32_t scale = 0, order = 0;
    Repeated raw{3, true}, exceptionIndex{7, false}, exceptionValue{8, false};
    std::uint64_t kept = 0;  // 0: every delta is present; else how many are
    Unknown unknown;
};
Numbers numbers(const Msg& m);

struct Attribute {
    bool ok = true;
    Span name, value;
    Unknown unknown;
};
/// An attribute of an Extras at `level` - 1.
Attribute attribute(Span s, int level);

struct Extras {
    Msg self;
    bool ok = true;
    std::size_t attributes = 0, elements = 0;
    Unknown unknown;
};
Extras extras(const Msg& m);

struct Path {
    Msg self;
    bool ok = true;
    Repeated halfedges{1, false};
    std::uint32_t vertex = 0;
    Scalar s0;  // cycles only
    Unknown unknown;
};
Path path(const Msg& m, bool cycle);

struct AnimatedCycle {
    Msg self;
    bool ok = true;
    Repeated nodes{2, false};
    Unknown unknown;
};
AnimatedCycle animatedCycle(Span s);

/// The fields every cell message has; each kind adds its own. One small struct per kind, so
/// that the view of a key vertex (the most frequent cell) costs little to set up.
struct CellCommon {
    Msg self;
    bool ok = true;
    std::uint32_t id = 0;
    Repeated color{0, false}, colorRaw{0, true};
    Msg extras;
    Unknown unknown;
    bool arraysWellFormed() const { return !color.malformed && !colorRaw.malformed; }
};
struct KeyVertexCell : CellCommon {
    static constexpr CellKind kKind = CellKind::KeyVertex;
    static constexpr int kColor = 8;
    Scalar time, x, y;
};
struct KeyEdgeCell : CellCommon {
    static constexpr CellKind kKind = CellKind::KeyEdge;
    static constexpr int kColor = 10;
    Scalar time;
    bool closed = false;
    std::uint32_t start = 0, end = 0;
    Msg curve[3];  // x, y, width
    std::uint64_t samples = 0;
};
struct KeyFaceCell : CellCommon {
    static constexpr CellKind kKind = CellKind::KeyFace;
    static constexpr int kColor = 6;
    Scalar time;
    std::size_t cycles = 0;
    int winding = 0;
};
struct InbetweenVertexCell : CellCommon {
    static constexpr CellKind kKind = CellKind::InbetweenVertex;
    static constexpr int kColor = 4;
    std::uint32_t before = 0, after = 0;
};
struct InbetweenEdgeCell : CellCommon {
    static constexpr CellKind kKind = CellKind::InbetweenEdge;
    static constexpr int kColor = 9;
    bool closed = false;
    Msg beforePath, afterPath, beforeCycle, afterCycle;
    Repeated startIds{5, false}, endIds{6, false};
    bool arraysWellFormed() const { return CellCommon::arraysWellFormed() && !startIds.malformed && !endIds.malformed; }
};
struct InbetweenFaceCell : CellCommon {
    static constexpr CellKind kKind = CellKind::InbetweenFace;
    static constexpr int kColor = 6;
    Repeated beforeFaces{2, false}, afterFaces{3, false};
    std::size_t cycles = 0;
    int winding = 0;
    bool arraysWellFormed() const {
        return CellCommon::arraysWellFormed() && !beforeFaces.malformed && !afterFaces.malformed;
    }
};
/// The view of one cell message of type C (one of the six above), at wire::kCellLevel.
template <class C>
C cell(Span s);

struct Background {
    Msg self;
    Repeated color{1, false}, colorRaw{2, true};
    Span image;
    Scalar positionX, positionY, width, height, opacity;
    bool fixedSize = false, noHold = false;
    int repeat = 0;
    Msg extras;
    Unknown unknown;
};
Background background(const Msg& m);

struct Layer {
    Msg self;
    Span name;
    bool hidden = false;
    Msg background;
    PerKind<std::size_t> cells;
    Repeated order{10, false}, orderIndex{11, false}, curveDeltas{12, false};
    Msg extras;
    Unknown unknown;
};
/// Takes one field of a layer (the first pass walks layers; check.cpp); false: unknown.
bool layerField(Layer& l, const Field& x);

struct Playback {
    Msg self;
    Scalar start, end, fps;
    int mode = 0;
    bool subframes = false;
    Msg extras;
    Unknown unknown;
};
Playback playback(const Msg& m);

struct Canvas {
    Msg self;
    Scalar x, y, width, height;
    Msg extras;
    Unknown unknown;
};
Canvas canvas(const Msg& m);

struct MetaEntry {
    Span key, value;
    Unknown unknown;
};
MetaEntry metaEntry(Span s);

struct Document {
    Msg self;
    std::size_t meta = 0, layers = 0;
    Msg playback, canvas, extras;
    Unknown unknown;
};
Document document(Span s);

}  // namespace vac::binary::view
