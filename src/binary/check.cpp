// SPDX-License-Identifier: MIT
#include "binary/check.hpp"

#include "binary/wire.hpp"

namespace vac::binary {

namespace {

using Byte = unsigned char;

// The messages of vac.proto whose length-delimited fields need a look inside.
enum class M {
    Opaque,
    PackedVarint,
    PackedFixed64,
    Document,
    Meta,
    Playback,
    Canvas,
    Layer,
    Background,
    KeyVertex,
    KeyEdge,
    KeyFace,
    InbetweenVertex,
    InbetweenEdge,
    InbetweenFace,
    Numbers,
    Path,
    Cycle,
    AnimatedCycle,
    Extras,
    Attribute,
    TimeIndex,
    TimeChunk
};

// What the length-delimited field `f` of message `m` holds (spec/vac.proto).
M inside(M m, std::uint64_t f) {
    switch (m) {
        case M::Document:
            return f == 1    ? M::Meta
                   : f == 2  ? M::Playback
                   : f == 3  ? M::Canvas
                   : f == 4  ? M::Layer
                   : f == 5  ? M::TimeIndex
                   : f == 15 ? M::Extras
                             : M::Opaque;
        case M::TimeIndex: return f == 1 ? M::TimeChunk : M::Opaque;
        case M::TimeChunk: return f == 6 ? M::PackedVarint : M::Opaque;
        case M::Playback:
        case M::Canvas: return f == 15 ? M::Extras : M::Opaque;
        case M::Layer:
            if (f == 3) return M::Background;
            if (f >= 4 && f <= 9) return static_cast<M>(static_cast<int>(M::KeyVertex) + static_cast<int>(f - 4));
            return f == 10 || f == 11 || f == 12 ? M::PackedVarint : f == 15 ? M::Extras : M::Opaque;
        case M::Background:
            return f == 1 ? M::PackedVarint : f == 2 ? M::PackedFixed64 : f == 15 ? M::Extras : M::Opaque;
        case M::KeyVertex:
            return f == 8 ? M::PackedVarint : f == 9 ? M::PackedFixed64 : f == 15 ? M::Extras : M::Opaque;
        case M::KeyEdge:
            return f >= 7 && f <= 9 ? M::Numbers
                   : f == 10        ? M::PackedVarint
                   : f == 11        ? M::PackedFixed64
                   : f == 15        ? M::Extras
                                    : M::Opaque;
        case M::KeyFace:
            return f == 4    ? M::Cycle
                   : f == 6  ? M::PackedVarint
                   : f == 7  ? M::PackedFixed64
                   : f == 15 ? M::Extras
                             : M::Opaque;
        case M::InbetweenVertex:
            return f == 4 ? M::PackedVarint : f == 5 ? M::PackedFixed64 : f == 15 ? M::Extras : M::Opaque;
        case M::InbetweenEdge:
            return f == 3 || f == 4             ? M::Path
                   : f == 5 || f == 6 || f == 9 ? M::PackedVarint
                   : f == 7 || f == 8           ? M::Cycle
                   : f == 10                    ? M::PackedFixed64
                   : f == 15                    ? M::Extras
                                                : M::Opaque;
        case M::InbetweenFace:
            return f == 2 || f == 3 || f == 6 ? M::PackedVarint
                   : f == 4                   ? M::AnimatedCycle
                   : f == 7                   ? M::PackedFixed64
                   : f == 15                  ? M::Extras
                                              : M::Opaque;
        case M::Numbers: return f == 7 || f == 8 ? M::PackedVarint : f == 3 ? M::PackedFixed64 : M::Opaque;
        case M::Path:
        case M::Cycle: return f == 1 ? M::PackedVarint : M::Opaque;
        case M::AnimatedCycle: return f == 2 ? M::PackedVarint : M::Opaque;
        case M::Extras: return f == 1 ? M::Attribute : M::Opaque;
        default: return M::Opaque;
    }
}

bool packedVarints(const Byte* p, const Byte* end) {
    std::size_t n = 0;
    return wire::countVarints(p, end, n);
}

bool wellFormed(M m, const Byte* p, const Byte* end, int depth);

bool content(M m, const Byte* b, const Byte* e, int depth) {
    switch (m) {
        case M::Opaque: return true;
        case M::PackedVarint: return packedVarints(b, e);
        case M::PackedFixed64: return (e - b) % 8 == 0;
        default: return wellFormed(m, b, e, depth - 1);
    }
}

// `depth`: what is left of the nesting budget at this message (spec 10.4.5 rule 6).
bool wellFormed(M m, const Byte* p, const Byte* end, int depth) {
    if (depth < 0) return false;
    while (p < end) {
        wire::Field x;
        if (wire::next(p, end, x, depth) != wire::Fault::None) return false;
        if (x.type == wire::kLen && !content(inside(m, x.number), x.bytes.b, x.bytes.e, depth)) return false;
    }
    return true;
}

const Byte* bytesOf(std::string_view s) { return reinterpret_cast<const Byte*>(s.data()); }

M messageOf(Message m) {
    static constexpr M kMessages[] = {M::Document, M::Layer,           M::KeyVertex,     M::KeyEdge,
                                      M::KeyFace,  M::InbetweenVertex, M::InbetweenEdge, M::InbetweenFace};
    return kMessages[static_cast<int>(m)];
}

}  // namespace

Message cellMessage(CellKind kind) {
    return static_cast<Message>(static_cast<int>(Message::KeyVertex) +
                                static_cast<int>(kCellFieldNumber[kind] - kFirstCellField));
}

bool wellFormed(Message m, std::string_view bytes, int depth) {
    return wellFormed(messageOf(m), bytesOf(bytes), bytesOf(bytes) + bytes.size(), depth);
}

bool cellWellFormed(CellKind kind, std::string_view bytes) {
    if (!isCellKind(kind)) return true;
    return wellFormed(cellMessage(kind), bytes, wire::kMaxDepth - wire::kCellLevel);
}

bool cellsWellFormed(std::string_view payload, std::uint64_t base, const SourceMap& map) {
    const Byte* b = bytesOf(payload);
    const Byte* end = b + payload.size();
    for (const SourceMap::LayerMap& lm : map.layers)
        for (CellKind kind : kCellKinds)
            for (std::uint64_t at : lm.cells[kind]) {
                if (!cellWellFormed(kind, wire::valueAt(b + (at - base), end).str())) return false;
            }
    return true;
}

Scan scanPayload(std::string_view payload, std::uint64_t base, const Limits& lim, SourceMap& map) {
    Scan s;
    const Byte* begin = bytesOf(payload);
    auto limitHit = [&](Code code, std::string msg, std::uint64_t at) {
        s.limited = true;
        s.limit = code;
        s.limitMessage = std::move(msg);
        s.limitAt = at;
        return false;
    };
    WireError err;
    std::size_t layers = 0;
    bool walked = wire::fields(
        payload, 0, "", err, [&](std::uint64_t field, unsigned type, const Byte* b, const Byte* e, std::uint64_t at) {
            if (type != wire::kLen) return true;
            if (field != 4) {
                s.wellFormed = s.wellFormed && content(inside(M::Document, field), b, e, wire::kMaxDepth);
                return true;
            }
            const std::size_t li = layers++;
            if (li >= lim.maxLayers)
                return limitHit(Code::LimitLayers,
                                "the document has more layers than the limit of " + std::to_string(lim.maxLayers), at);
            map.layers.emplace_back();
            SourceMap::LayerMap& lm = map.layers.back();
            lm.offset = base + at;
            std::uint64_t cells = 0;
            std::string path = "/layers[" + std::to_string(li) + "]";
            s.layers.emplace_back();
            view::Layer& lv = s.layers.back();
            lv.self = view::Msg::of(view::Span{b, e}, wire::kLayerLevel);
            return wire::fields(
                wire::view(b, e), static_cast<std::uint64_t>(b - begin), path.c_str(), err,
                [&](std::uint64_t f, unsigned t, const Byte* cb, const Byte* ce, std::uint64_t cellAt) {
                    if (t == wire::kLen && isCellField(f)) {  // a cell: the hot case
                        const CellKind kind = kindOfField(f);
                        ++lv.cells[kind];
                        if (++cells > lim.maxCells)
                            return limitHit(Code::LimitCells,
                                            "layer " + std::to_string(li) + " has more cells than the limit of " +
                                                std::to_string(lim.maxCells),
                                            cellAt);
                        // The decoder checks the cell's content as it reads it.
                        lm.cells[kind].push_back(base + cellAt);
                        return true;
                    }
                    view::Field x;
                    x.number = static_cast<std::uint32_t>(f);
                    x.type = t;
                    x.bytes = view::Span{cb, ce};
                    if (t == wire::kVarint) {
                        const Byte* q = cb;
                        wire::varint(q, ce, x.value);
                    }
                    if (!view::layerField(lv, x)) lv.unknown.add(x.number);
                    // Packed arrays were counted (and checked) by layerField.
                    if (t == wire::kLen && (f < 10 || f > 12))
                        s.wellFormed =
                            s.wellFormed && content(inside(M::Layer, f), cb, ce, wire::kMaxDepth - wire::kLayerLevel);
                    s.wellFormed =
                        s.wellFormed && !lv.order.malformed && !lv.orderIndex.malformed && !lv.curveDeltas.malformed;
                    return true;
                },
                wire::kLayerLevel);
        });
    if (!walked && !s.limited) s.wellFormed = false;
    return s;
}

WireError diagnoseMalformed(std::string_view payload) {
    WireError err;
    auto noLayer = [](std::size_t, std::string_view, std::uint64_t) { return true; };
    auto cell = [&](std::size_t li, CellKind kind, std::size_t index, std::string_view bytes, std::uint64_t offset) {
        if (cellWellFormed(kind, bytes)) return true;
        wire::describe(err, offset,
                       "/layers[" + std::to_string(li) + "]/" + kCellField[kind] + "[" + std::to_string(index) + "]",
                       std::string("the cell is not a well-formed vac.pb.") + kCellMessage[kind] + " message");
        return false;
    };
    // The first malformed cell, or the first fault of the document and layer levels, in
    // payload order.
    if (!walkPayload(payload, noLayer, cell, err)) return err;
    auto layer = [&](std::size_t li, std::string_view bytes, std::uint64_t offset) {
        if (wellFormed(Message::Layer, bytes, wire::kMaxDepth - wire::kLayerLevel)) return true;
        wire::describe(err, offset, "/layers[" + std::to_string(li) + "]",
                       "the layer is not a well-formed vac.pb.Layer message");
        return false;
    };
    auto anyCell = [](std::size_t, CellKind, std::size_t, std::string_view, std::uint64_t) { return true; };
    if (!walkPayload(payload, layer, anyCell, err)) return err;
    wire::describe(err, 0, "", "the payload is not a well-formed vac.pb.Document message");
    return err;
}

}  // namespace vac::binary
