// SPDX-License-Identifier: MIT
// The time slice (spec 6.12): key cells at t, and inbetween cells alive at t turned into
// key cells at t that keep their ids.
#include "vac/slice.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "eval/engine.hpp"

namespace vac {

namespace {

// The slice cell of one alive source cell, before it is appended to the layer.
struct Piece {
    CellRef source;
    CellKind kind = CellKind::KeyVertex;
    KeyVertex vertex;
    KeyEdge edge;
    KeyFace face;
    bool ok = false;
};

bool finite(double v) { return std::isfinite(v); }
bool finite(const Color& c) { return finite(c.r) && finite(c.g) && finite(c.b) && finite(c.a); }

// A slice cell holds only finite numbers (6.12): a key cell of the source that does not
// (invalid input, NON_FINITE_NUMBER) or an evaluation that overflowed (6.14.1) is left out.
bool finiteCell(const KeyVertex& v) { return finite(v.position.x) && finite(v.position.y) && finite(v.color); }
bool finiteCell(const KeyEdge& e) {
    return finite(e.color) && curveMagnitude(e.curve) < INFINITY;
}
bool finiteCell(const KeyFace& f) {
    for (const Cycle& c : f.cycles)
        if (!c.isVertex() && !finite(c.s0)) return false;
    return finite(f.color);
}

Layer sliceWith(const EvalEngine& ev, double t, std::vector<SliceSkip>& skipped, std::vector<CellRef>* sources,
                int layerIndex) {
    const Layer& src = ev.layer();
    Layer out;
    out.name = src.name;
    out.visible = src.visible;
    out.background = src.background;
    out.extras = src.extras;
    std::vector<CellRef> alive = ev.cellsAt(t);
    std::vector<Piece> pieces(alive.size());
    auto skip = [&](CellRef r, EvalError e) { skipped.push_back(SliceSkip{layerIndex, src.idOf(r), e}); };
    // Vertices and edges first, so faces can check that their cycles' cells made it.
    std::vector<std::pair<Id, std::size_t>> madeIds;
    for (std::size_t k = 0; k < alive.size(); ++k) {
        CellRef r = alive[k];
        Piece& p = pieces[k];
        p.source = r;
        EvalError err = EvalError::None;
        switch (r.kind) {
            case CellKind::KeyVertex:
                p.kind = CellKind::KeyVertex;
                p.vertex = src.keyVertices[r.index];
                p.ok = true;
                break;
            case CellKind::KeyEdge:
                p.kind = CellKind::KeyEdge;
                p.edge = src.keyEdges[r.index];
                p.ok = true;
                break;
            case CellKind::InbetweenVertex: {
                const InbetweenVertex& iv = src.inbetweenVertices[r.index];
                auto pos = ev.vertexPosition(r, t, &err);
                if (!pos) break;
                p.kind = CellKind::KeyVertex;
                p.vertex = KeyVertex{iv.id, t, *pos, iv.color, {}};
                p.ok = true;
                break;
            }
            case CellKind::InbetweenEdge: {
                const InbetweenEdge& e = src.inbetweenEdges[r.index];
                p.kind = CellKind::KeyEdge;
                p.edge = KeyEdge{};
                p.edge.id = e.id;
                p.edge.time = t;
                p.edge.closed = e.closed;
                p.edge.color = e.color;
                if (!ev.edgeCurve(r, t, p.edge.curve, &err)) break;
                if (!e.closed) {
                    auto s = ev.animatedVertexAt(e.start, t, &err);
                    auto f = ev.animatedVertexAt(e.end, t, &err);
                    if (!s || !f) break;
                    p.edge.start = s->cell;
                    p.edge.end = f->cell;
                }
                p.ok = true;
                break;
            }
            case CellKind::KeyFace:
            case CellKind::InbetweenFace: p.kind = CellKind::KeyFace; continue;  // second pass
        }
        if (p.ok && !(p.kind == CellKind::KeyVertex ? finiteCell(p.vertex) : finiteCell(p.edge))) {
            p.ok = false;
            err = EvalError::NonFinite;
        }
        if (p.ok) madeIds.emplace_back(src.idOf(r), k);
        else skip(r, err);
    }
    std::sort(madeIds.begin(), madeIds.end());
    auto madeKind = [&](Id id, CellKind kind) {
        auto it = std::lower_bound(madeIds.begin(), madeIds.end(), std::make_pair(id, std::size_t{0}));
        return it != madeIds.end() && it->first == id && pieces[it->second].kind == kind;
    };
    // Open edges end on vertices of the slice (an unevaluable vertex drops its edges).
    for (std::size_t k = 0; k < alive.size(); ++k) {
        Piece& p = pieces[k];
        if (!p.ok || p.kind != CellKind::KeyEdge || p.edge.closed) continue;
        if (!madeKind(p.edge.start, CellKind::KeyVertex) || !madeKind(p.edge.end, CellKind::KeyVertex)) {
            p.ok = false;
            skip(p.source, EvalError::BadReference);
        }
    }
    std::vector<FaceCycle> cycles;
    for (std::size_t k = 0; k < alive.size(); ++k) {
        Piece& p = pieces[k];
        if (p.kind != CellKind::KeyFace) continue;
        CellRef r = p.source;
        EvalError err = EvalError::None;
        if (r.kind == CellKind::KeyFace) {
            p.face = src.keyFaces[r.index];
        } else {
            const InbetweenFace& f = src.inbetweenFaces[r.index];
            cycles.assign(f.cycles.size(), FaceCycle{});
            bool ok = true;
            for (std::size_t c = 0; c < f.cycles.size() && ok; ++c) ok = ev.animatedCycleCells(f.cycles[c], t, cycles[c], &err);
            if (!ok) {
                skip(r, err);
                continue;
            }
            p.face = KeyFace{f.id, t, {}, f.winding, f.color, {}};
            for (const FaceCycle& c : cycles) {
                Cycle cy;
                if (c.kind == CycleKind::Steiner) cy.vertex = c.vertex;
                else cy.halfedges = c.halfedges;
                p.face.cycles.push_back(std::move(cy));
            }
        }
        bool ok = true;
        for (const Cycle& c : p.face.cycles) {
            if (c.isVertex()) ok = ok && madeKind(c.vertex, CellKind::KeyVertex);
            for (const Halfedge& h : c.halfedges) ok = ok && madeKind(h.edge, CellKind::KeyEdge);
        }
        if (!ok) {
            skip(r, EvalError::BadReference);
            continue;
        }
        if (!finiteCell(p.face)) {
            skip(r, EvalError::NonFinite);
            continue;
        }
        p.ok = true;
    }
    for (const Piece& p : pieces) {
        if (!p.ok) continue;
        CellRef ref;
        ref.kind = p.kind;
        switch (p.kind) {
            case CellKind::KeyVertex:
                ref.index = static_cast<std::uint32_t>(out.keyVertices.size());
                out.keyVertices.push_back(p.vertex);
                break;
            case CellKind::KeyEdge:
                ref.index = static_cast<std::uint32_t>(out.keyEdges.size());
                out.keyEdges.push_back(p.edge);
                break;
            default:
                ref.index = static_cast<std::uint32_t>(out.keyFaces.size());
                out.keyFaces.push_back(p.face);
                break;
        }
        out.order.push_back(ref);
        if (sources) sources->push_back(p.source);
    }
    return out;
}

}  // namespace

Layer sliceLayer(const Evaluator& ev, double t, std::vector<SliceSkip>& skipped, std::vector<CellRef>* sources,
                 int layerIndex) {
    return sliceWith(ev.impl().engine, t, skipped, sources, layerIndex);
}

DocumentEvaluator::DocumentEvaluator(const Document& doc, EvalOptions options) : doc_(doc) {
    layers_.reserve(doc.layers.size());
    for (const Layer& l : doc.layers) layers_.push_back(std::make_unique<Evaluator>(l, options));
}

SliceResult DocumentEvaluator::slice(double t) const {
    SliceResult r;
    r.document.versionMajor = doc_.versionMajor;
    r.document.versionMinor = doc_.versionMinor;
    r.document.meta = doc_.meta;
    r.document.playback = doc_.playback;
    r.document.canvas = doc_.canvas;
    r.document.extras = doc_.extras;
    r.sources.resize(layers_.size());
    for (std::size_t i = 0; i < layers_.size(); ++i)
        r.document.layers.push_back(sliceLayer(*layers_[i], t, r.skipped, &r.sources[i], static_cast<int>(i)));
    return r;
}

SliceResult slice(const Document& doc, double t, EvalOptions options) {
    return DocumentEvaluator(doc, options).slice(t);
}

}  // namespace vac
