// SPDX-License-Identifier: MIT
// The test oracle for the direct encoder (src/binary/encode.cpp): the same model -> payload
// mapping (spec 10.4) built as a libprotobuf message tree, so that libprotobuf's serialisation
// of it can be compared with the direct encoder's bytes (spec 10.5.6).
#include "binary_oracle.hpp"

#include "binary/decimal.hpp"

namespace vac::binary {

namespace {

// A double scalar: omitted when it is the default (bit for bit), else decimal or raw.
template <class Dec, class Raw>
void scalar(double v, double def, Dec&& dec, Raw&& raw) {
    if (sameBits(v, def)) return;
    std::uint64_t code = 0;
    if (encodeScalar(v, code)) dec(code);
    else raw(v);
}
#define VAC_PUT(msg, field, value, def)                                                  \
    scalar((value), (def), [&](std::uint64_t code_) { (msg).set_##field##_dec(code_); }, \
           [&](double raw_) { (msg).set_##field##_raw(raw_); })

template <class M>
void putColor(M& m, const Color& c, const Color& def) {
    if (c == def) return;
    const double v[4] = {c.r, c.g, c.b, c.a};
    std::uint64_t codes[4];
    bool decimal = true;
    for (int i = 0; i < 4 && decimal; ++i) decimal = encodeScalar(v[i], codes[i]);
    for (int i = 0; i < 4; ++i) {
        if (decimal) m.add_color(codes[i]);
        else m.add_color_raw(v[i]);
    }
}

template <class M>
void putExtras(M& m, const Extras& e) {
    if (e.empty()) return;
    pb::Extras* out = m.mutable_extras();
    for (const ExtraAttribute& a : e.attributes) {
        pb::Attribute* x = out->add_attributes();
        x->set_name(a.name);
        x->set_value(a.value);
    }
    for (const std::string& s : e.elements) out->add_elements(s);
}

// A curve (spec 10.4.2): `samples`, and per coordinate (member `m` of every sample) a
// Numbers whose decimal deltas go to the layer's `curve_deltas`, in the order the key edges
// and their sequences are written.
struct CurveWriter {
    google::protobuf::RepeatedField<std::int64_t>* layerDeltas = nullptr;
    SequenceCode code[3];
    bool decimal[3] = {};
    std::vector<std::int64_t> scratch;

    void put(pb::KeyEdge& m, const std::vector<Sample>& curve) {
        if (curve.empty()) return;
        const std::size_t n = curve.size(), stride = sizeof(Sample) / sizeof(double);
        m.set_samples(n);
        std::size_t zeros[3] = {0, 0, 0};
        for (int j = 0; j < 3; ++j) {
            decimal[j] = encodeSequence(&curve[0].x + j, n, stride, code[j], scratch);
            zeros[j] = decimal[j] ? code[j].zeros : 0;
        }
        keepZerosBack(n, zeros);
        pb::Numbers* (pb::KeyEdge::*out[3])() = {&pb::KeyEdge::mutable_curve_x, &pb::KeyEdge::mutable_curve_y,
                                                 &pb::KeyEdge::mutable_curve_width};
        for (int j = 0; j < 3; ++j) {
            const SequenceCode& c = code[j];
            const std::size_t left = zeros[j];
            // An absent Numbers is scale 0, order 0, nothing left out: the message is omitted.
            if (decimal[j] && !c.scale && !c.order && !left && c.exceptionIndex.empty()) {
                forEachDelta(c, n, [&](std::int64_t d) { layerDeltas->Add(d); });
                continue;
            }
            pb::Numbers& o = *(m.*out[j])();
            if (!decimal[j]) {
                auto* raw = o.mutable_raw();
                raw->Resize(static_cast<int>(n), 0.0);
                double* r = raw->mutable_data();
                for (std::size_t i = 0; i < n; ++i) r[i] = (&curve[0].x)[j + i * stride];
                continue;
            }
            o.set_scale(c.scale);
            o.set_order(c.order);
            if (left) o.set_kept(n - left);
            forEachDelta(c, n - left, [&](std::int64_t d) { layerDeltas->Add(d); });
            o.mutable_exception_index()->Add(c.exceptionIndex.begin(), c.exceptionIndex.end());
            o.mutable_exception_value()->Add(c.exceptionValue.begin(), c.exceptionValue.end());
        }
    }
};

template <class R>
void putHalfedges(R* out, const std::vector<Halfedge>& hs) {
    out->Reserve(static_cast<int>(hs.size()));
    for (const Halfedge& h : hs) out->Add((static_cast<std::uint64_t>(h.edge) << 1) | (h.forward ? 0u : 1u));
}

void putPath(pb::Path& out, const Path& p) {
    putHalfedges(out.mutable_halfedges(), p.halfedges);
    out.set_vertex(p.vertex);
}

void putCycle(pb::Cycle& out, const Cycle& c) {
    putHalfedges(out.mutable_halfedges(), c.halfedges);
    out.set_vertex(c.vertex);
    VAC_PUT(out, s0, c.s0, 0.0);
}

template <class R>
void putIds(R* out, const std::vector<Id>& ids) {
    out->Add(ids.begin(), ids.end());
}

const Color kBlack;

bool putCells(pb::Layer& out, const Layer& l, std::string& error) {
    CurveWriter curves;
    curves.layerDeltas = out.mutable_curve_deltas();
    auto* kvs = out.mutable_key_vertices();
    kvs->Reserve(static_cast<int>(l.keyVertices.size()));
    for (const KeyVertex& c : l.keyVertices) {
        pb::KeyVertex& m = *kvs->Add();
        m.set_id(c.id);
        VAC_PUT(m, time, c.time, 0.0);
        VAC_PUT(m, x, c.position.x, 0.0);
        VAC_PUT(m, y, c.position.y, 0.0);
        putColor(m, c.color, kBlack);
        putExtras(m, c.extras);
    }
    auto* kes = out.mutable_key_edges();
    kes->Reserve(static_cast<int>(l.keyEdges.size()));
    for (const KeyEdge& c : l.keyEdges) {
        pb::KeyEdge& m = *kes->Add();
        m.set_id(c.id);
        VAC_PUT(m, time, c.time, 0.0);
        m.set_closed(c.closed);
        m.set_start(c.start);
        m.set_end(c.end);
        curves.put(m, c.curve);
        putColor(m, c.color, kBlack);
        putExtras(m, c.extras);
    }
    for (const KeyFace& c : l.keyFaces) {
        pb::KeyFace& m = *out.add_key_faces();
        m.set_id(c.id);
        VAC_PUT(m, time, c.time, 0.0);
        for (const Cycle& cy : c.cycles) putCycle(*m.add_cycles(), cy);
        m.set_winding(static_cast<pb::Winding>(c.winding));
        putColor(m, c.color, kBlack);
        putExtras(m, c.extras);
    }
    for (const InbetweenVertex& c : l.inbetweenVertices) {
        pb::InbetweenVertex& m = *out.add_inbetween_vertices();
        m.set_id(c.id);
        m.set_before(c.before);
        m.set_after(c.after);
        putColor(m, c.color, kBlack);
        putExtras(m, c.extras);
    }
    for (const InbetweenEdge& c : l.inbetweenEdges) {
        pb::InbetweenEdge& m = *out.add_inbetween_edges();
        m.set_id(c.id);
        m.set_closed(c.closed);
        const Path none;
        const Cycle noCycle;
        if (!(c.beforePath == none)) putPath(*m.mutable_before_path(), c.beforePath);
        if (!(c.afterPath == none)) putPath(*m.mutable_after_path(), c.afterPath);
        putIds(m.mutable_start(), c.start.vertices);
        putIds(m.mutable_end(), c.end.vertices);
        if (!(c.beforeCycle == noCycle)) putCycle(*m.mutable_before_cycle(), c.beforeCycle);
        if (!(c.afterCycle == noCycle)) putCycle(*m.mutable_after_cycle(), c.afterCycle);
        putColor(m, c.color, kBlack);
        putExtras(m, c.extras);
    }
    for (const InbetweenFace& c : l.inbetweenFaces) {
        pb::InbetweenFace& m = *out.add_inbetween_faces();
        m.set_id(c.id);
        putIds(m.mutable_before_faces(), c.beforeFaces);
        putIds(m.mutable_after_faces(), c.afterFaces);
        for (const AnimatedCycle& ac : c.cycles) {
            auto* nodes = m.add_cycles()->mutable_nodes();
            nodes->Reserve(static_cast<int>(6 * ac.nodes.size()));
            std::uint32_t previous = ~std::uint32_t{0};  // so that the first gap is the label
            for (const AnimatedCycleNode& n : ac.nodes) {
                if (static_cast<unsigned>(n.orientation) > 2) {
                    error = "an animated-cycle node has an orientation (" +
                            std::to_string(static_cast<unsigned>(n.orientation)) + ") the format does not define";
                    return false;
                }
                // Label gaps (mod 2^32) with the orientation; links as label + 1 (mod 2^32):
                // kNullLabel becomes 0 (spec 10.4.3).
                const std::uint32_t gap = n.label - previous - 1u;
                previous = n.label;
                const std::uint64_t v[6] = {std::uint64_t{gap} * 3 + static_cast<std::uint64_t>(n.orientation),
                                            n.cell,
                                            n.previous + 1u,
                                            n.next + 1u,
                                            n.before + 1u,
                                            n.after + 1u};
                nodes->Add(v, v + 6);
            }
        }
        m.set_winding(static_cast<pb::Winding>(c.winding));
        putColor(m, c.color, kBlack);
        putExtras(m, c.extras);
    }
    return true;
}

bool putOrder(pb::Layer& out, const Layer& l, std::string& error) {
    std::uint32_t next[7] = {0, 0, 0, 0, 0, 0, 0};
    bool implicit = true;
    auto* kinds = out.mutable_order();
    kinds->Reserve(static_cast<int>(l.order.size()));
    for (CellRef r : l.order) {
        unsigned k = static_cast<unsigned>(r.kind);
        if (k > 6 || k == 3) {
            error = "the depth order holds a cell kind (" + std::to_string(k) + ") the format does not define";
            return false;
        }
        kinds->AddAlreadyReserved(static_cast<int>(k));
        implicit = implicit && r.index == next[k];
        ++next[k];
    }
    if (!implicit) {
        auto* idx = out.mutable_order_index();
        idx->Reserve(static_cast<int>(l.order.size()));
        for (CellRef r : l.order) idx->AddAlreadyReserved(r.index);
    }
    return true;
}

void putBackground(pb::Background& m, const Background& b) {
    const Background def;
    putColor(m, b.color, def.color);
    m.set_image(b.image);
    VAC_PUT(m, position_x, b.position.x, def.position.x);
    VAC_PUT(m, position_y, b.position.y, def.position.y);
    m.set_fixed_size(!b.cover);
    VAC_PUT(m, width, b.size.x, def.size.x);
    VAC_PUT(m, height, b.size.y, def.size.y);
    m.set_repeat(static_cast<pb::Repeat>(b.repeat));
    VAC_PUT(m, opacity, b.opacity, def.opacity);
    m.set_no_hold(!b.hold);
    putExtras(m, b.extras);
}

}  // namespace

bool toMessage(const Document& doc, pb::Document& out, std::string& error) {
    for (const MetaEntry& e : doc.meta) {
        pb::MetaEntry* m = out.add_meta();
        m->set_key(e.key);
        m->set_value(e.value);
    }
    if (doc.playback) {
        const Playback& p = *doc.playback;
        const Playback def;
        pb::Playback& m = *out.mutable_playback();
        VAC_PUT(m, start, p.start, def.start);
        VAC_PUT(m, end, p.end, def.end);
        VAC_PUT(m, fps, p.fps, def.fps);
        m.set_mode(static_cast<pb::PlayMode>(p.mode));
        m.set_subframes(p.subframes);
        putExtras(m, p.extras);
    }
    if (doc.canvas) {
        const Canvas& c = *doc.canvas;
        pb::Canvas& m = *out.mutable_canvas();
        VAC_PUT(m, x, c.x, 0.0);
        VAC_PUT(m, y, c.y, 0.0);
        VAC_PUT(m, width, c.width, 0.0);
        VAC_PUT(m, height, c.height, 0.0);
        putExtras(m, c.extras);
    }
    out.mutable_layers()->Reserve(static_cast<int>(doc.layers.size()));
    for (const Layer& l : doc.layers) {
        pb::Layer& m = *out.add_layers();
        m.set_name(l.name);
        m.set_hidden(!l.visible);
        if (l.background) putBackground(*m.mutable_background(), *l.background);
        if (!putCells(m, l, error) || !putOrder(m, l, error)) return false;
        putExtras(m, l.extras);
    }
    putExtras(out, doc.extras);
    return true;
}

}  // namespace vac::binary
