// SPDX-License-Identifier: MIT
// The time slice (spec 6.12): key cells at t, and inbetween cells alive at t turned into
// key cells at t that keep their ids.
#include "vac/slice.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "eval/cycle_index.hpp"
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
bool finiteCell(const KeyEdge& e) { return finite(e.color) && curveMagnitude(e.curve) < INFINITY; }
bool finiteCell(const KeyFace& f) {
    for (const Cycle& c : f.cycles)
        if (!c.isVertex() && !finite(c.s0)) return false;
    return finite(f.color);
}

// One layer's slice at t, in steps: every alive vertex and edge as a key cell at t, then the
// open edges whose end vertices did not make it dropped, then the faces (which check that
// their cycles' cells made it), then the cells that made it appended in depth order.
class Slicer {
public:
    Slicer(const EvalEngine& ev, double t, std::vector<SliceSkip>& skipped, int layerIndex)
        : ev_(ev), src_(ev.layer()), t_(t), skipped_(skipped), layerIndex_(layerIndex) {}

    Layer run(std::vector<CellRef>* sources) {
        const std::vector<CellRef> alive = ev_.cellsAt(t_);
        pieces_.resize(alive.size());
        for (std::size_t k = 0; k < alive.size(); ++k) vertexOrEdge(k, alive[k]);
        std::sort(madeIds_.begin(), madeIds_.end());
        dropDanglingEdges();
        for (Piece& p : pieces_)
            if (p.kind == CellKind::KeyFace) face(p);
        return assemble(sources);
    }

private:
    const EvalEngine& ev_;
    const Layer& src_;
    const double t_;
    std::vector<SliceSkip>& skipped_;
    const int layerIndex_;
    std::vector<Piece> pieces_;                        // one per alive cell, in depth order
    std::vector<std::pair<Id, std::size_t>> madeIds_;  // vertices and edges made (id, piece)
    std::vector<FaceCycle> cycles_;
    detail::WalkScratch walk_;

    void skip(CellRef r, EvalError e) { skipped_.push_back(SliceSkip{layerIndex_, src_.idOf(r), e}); }
    bool made(Id id, CellKind kind) const {
        auto it = std::lower_bound(madeIds_.begin(), madeIds_.end(), std::make_pair(id, std::size_t{0}));
        return it != madeIds_.end() && it->first == id && pieces_[it->second].kind == kind;
    }
    void vertexOrEdge(std::size_t k, CellRef r);
    void dropDanglingEdges();
    void face(Piece& p);
    Layer assemble(std::vector<CellRef>* sources) const;
};

// Faces are only marked here (second pass): they need the vertices and edges made first.
void Slicer::vertexOrEdge(std::size_t k, CellRef r) {
    Piece& p = pieces_[k];
    p.source = r;
    EvalError err = EvalError::None;
    switch (r.kind) {
        case CellKind::KeyVertex:
            p.kind = CellKind::KeyVertex;
            p.vertex = src_.keyVertices[r.index];
            p.ok = true;
            break;
        case CellKind::KeyEdge:
            p.kind = CellKind::KeyEdge;
            p.edge = src_.keyEdges[r.index];
            p.ok = true;
            break;
        case CellKind::InbetweenVertex: {
            const InbetweenVertex& iv = src_.inbetweenVertices[r.index];
            auto pos = ev_.vertexPosition(r, t_, &err);
            if (!pos) break;
            p.kind = CellKind::KeyVertex;
            p.vertex = KeyVertex{iv.id, t_, *pos, iv.color, {}};
            p.ok = true;
            break;
        }
        case CellKind::InbetweenEdge: {
            const InbetweenEdge& e = src_.inbetweenEdges[r.index];
            p.kind = CellKind::KeyEdge;
            p.edge = KeyEdge{};
            p.edge.id = e.id;
            p.edge.time = t_;
            p.edge.closed = e.closed;
            p.edge.color = e.color;
            if (!ev_.edgeCurve(r, t_, p.edge.curve, &err)) break;
            if (!e.closed) {
                auto s = ev_.animatedVertexAt(e.start, t_, &err);
                auto f = ev_.animatedVertexAt(e.end, t_, &err);
                if (!s || !f) break;
                p.edge.start = s->cell;
                p.edge.end = f->cell;
            }
            p.ok = true;
            break;
        }
        case CellKind::KeyFace:
        case CellKind::InbetweenFace: p.kind = CellKind::KeyFace; return;
    }
    if (p.ok && !(p.kind == CellKind::KeyVertex ? finiteCell(p.vertex) : finiteCell(p.edge))) {
        p.ok = false;
        err = EvalError::NonFinite;
    }
    if (p.ok) madeIds_.emplace_back(src_.idOf(r), k);
    else skip(r, err);
}

// Open edges end on vertices of the slice (an unevaluable vertex drops its edges).
void Slicer::dropDanglingEdges() {
    for (Piece& p : pieces_) {
        if (!p.ok || p.kind != CellKind::KeyEdge || p.edge.closed) continue;
        if (!made(p.edge.start, CellKind::KeyVertex) || !made(p.edge.end, CellKind::KeyVertex)) {
            p.ok = false;
            skip(p.source, EvalError::BadReference);
        }
    }
}

// A key face is copied; an inbetween face becomes a key face at t whose cycles are its
// animated cycles' cells at t (6.11).
void Slicer::face(Piece& p) {
    CellRef r = p.source;
    EvalError err = EvalError::None;
    if (r.kind == CellKind::KeyFace) {
        p.face = src_.keyFaces[r.index];
    } else {
        const InbetweenFace& f = src_.inbetweenFaces[r.index];
        cycles_.assign(f.cycles.size(), FaceCycle{});
        bool ok = true;
        for (std::size_t c = 0; c < f.cycles.size() && ok; ++c)
            ok = ev_.animatedCycleCells(f.cycles[c], t_, cycles_[c], walk_, &err);
        if (!ok) {
            skip(r, err);
            return;
        }
        p.face = KeyFace{f.id, t_, {}, f.winding, f.color, {}};
        for (const FaceCycle& c : cycles_) {
            Cycle cy;
            if (c.kind == CycleKind::Steiner) cy.vertex = c.vertex;
            else cy.halfedges = c.halfedges;
            p.face.cycles.push_back(std::move(cy));
        }
    }
    bool ok = true;
    for (const Cycle& c : p.face.cycles) {
        if (c.isVertex()) ok = ok && made(c.vertex, CellKind::KeyVertex);
        for (const Halfedge& h : c.halfedges) ok = ok && made(h.edge, CellKind::KeyEdge);
    }
    if (!ok) {
        skip(r, EvalError::BadReference);
        return;
    }
    if (!finiteCell(p.face)) {
        skip(r, EvalError::NonFinite);
        return;
    }
    p.ok = true;
}

Layer Slicer::assemble(std::vector<CellRef>* sources) const {
    Layer out;
    out.name = src_.name;
    out.visible = src_.visible;
    out.background = src_.background;
    out.extras = src_.extras;
    for (const Piece& p : pieces_) {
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
    return Slicer(ev.impl().engine, t, skipped, layerIndex).run(sources);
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
