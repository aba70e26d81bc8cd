// SPDX-License-Identifier: MIT
// Drawables at a time (spec/evaluation.md 6.19): the slice at t (6.12), then each of its key
// edges and faces as a drawable, in the slice's depth order.
#include <algorithm>
#include <cmath>

#include "eval/engine.hpp"
#include "render/outline.hpp"
#include "vac/query.hpp"
#include "vac/render.hpp"

namespace vac {

namespace {

EvalOptions evalOptions(const RenderOptions& o) {
    EvalOptions e;
    if (std::isfinite(o.ds) && o.ds > 0) e.ds = o.ds;
    return e;
}

}  // namespace

namespace {

// The rings of a key face, written into `rings`' storage (reused from one frame to the next):
// each cycle's polyline (6.3), Steiner cycles and cycles of fewer than three points left out,
// and cycles that do not resolve.
void faceRings(const Layer& layer, const IdIndex& index, const KeyFace& f, FaceCycle& c,
               std::vector<std::vector<Vec2>>& rings) {
    std::size_t n = 0;
    for (const Cycle& cy : f.cycles) {
        if (!keyCycleOf(layer, index, cy, c) || c.points.size() < 3) continue;
        if (n == rings.size()) rings.emplace_back();
        rings[n++].assign(c.points.begin(), c.points.end());
    }
    rings.resize(n);
}

// Fills out[used...] with the drawables of a layer's key cells, reusing the storage of
// drawables left from an earlier frame. With `owned`, the layer is a temporary whose curves
// are moved into the drawables instead of copied.
void fill(const Layer& layer, Layer* owned, int layerIndex, const RenderOptions& options, std::vector<Drawable>& out,
          std::size_t& used) {
    // Only key cycles are asked for, of this layer only: an id index, no evaluator.
    const IdIndex index = layer.keyFaces.empty() ? IdIndex() : IdIndex(layer);
    FaceCycle c;
    const render::CapArc cap(options.capSegments);
    std::vector<std::pair<std::size_t, std::uint32_t>> moves;  // (drawable, key edge): after the faces
    for (CellRef r : layer.order) {
        if (!layer.contains(r) || r.kind == CellKind::KeyVertex || !isKey(r.kind)) continue;
        if (used == out.size()) out.emplace_back();
        Drawable& d = out[used++];
        d.layer = layerIndex;
        d.type = layer.typeOf(r);
        if (r.kind == CellKind::KeyEdge) {
            const KeyEdge& e = layer.keyEdges[r.index];
            d.kind = DrawableKind::Stroke;
            d.cell = e.id;
            d.color = e.color;
            d.face.rings.clear();
            d.stroke.closed = e.closed;
            render::strokeOutline(e.curve, e.closed, cap, d.stroke);
            if (owned) moves.emplace_back(used - 1, r.index);  // faces further on still read the curve
            else d.stroke.centreLine = e.curve;
        } else {
            const KeyFace& f = layer.keyFaces[r.index];
            d.kind = DrawableKind::Face;
            d.cell = f.id;
            d.color = f.color;
            d.stroke = StrokeShape{};
            d.face.winding = f.winding;
            faceRings(layer, index, f, c, d.face.rings);
        }
    }
    for (const auto& m : moves) out[m.first].stroke.centreLine = std::move(owned->keyEdges[m.second].curve);
}

}  // namespace

void appendKeyCellDrawables(const Layer& layer, int layerIndex, const RenderOptions& options,
                            std::vector<Drawable>& out) {
    std::vector<Drawable> added;
    std::size_t used = 0;
    fill(layer, nullptr, layerIndex, options, added, used);
    out.insert(out.end(), std::make_move_iterator(added.begin()), std::make_move_iterator(added.end()));
}

FrameBuilder::FrameBuilder(const Document& doc, RenderOptions options)
    : evaluator_(doc, evalOptions(options)), options_(options) {}

FrameBuilder::~FrameBuilder() = default;

const Document& FrameBuilder::document() const noexcept { return evaluator_.document(); }

void FrameBuilder::appendLayer(std::size_t i, double t, Frame& out, std::size_t& used) const {
    const Evaluator& ev = evaluator_.layer(i);
    if (options_.visibleLayersOnly && !ev.layer().visible) return;
    std::vector<CellRef> sources;
    Layer s = sliceLayer(ev, t, out.skipped, &sources, static_cast<int>(i));
    std::size_t j = used;
    fill(s, &s, static_cast<int>(i), options_, out.drawables, used);
    // The drawables name the type of the cell they come from, inbetween or key.
    for (std::size_t k = 0; k < s.order.size(); ++k)
        if (s.order[k].kind != CellKind::KeyVertex) out.drawables[j++].type = ev.layer().typeOf(sources[k]);
}

void FrameBuilder::frameAt(double t, Frame& out) const {
    out.time = t;
    out.skipped.clear();
    std::size_t used = 0;
    for (std::size_t i = 0; i < evaluator_.layerCount(); ++i) appendLayer(i, t, out, used);
    out.drawables.resize(used);
}

Frame FrameBuilder::frameAt(double t) const {
    Frame f;
    frameAt(t, f);
    return f;
}

void FrameBuilder::layerFrameAt(std::size_t layer, double t, Frame& out) const {
    out.time = t;
    out.skipped.clear();
    std::size_t used = 0;
    if (layer < evaluator_.layerCount()) appendLayer(layer, t, out, used);
    out.drawables.resize(used);
}

std::vector<double> FrameBuilder::playbackTimes() const {
    constexpr double kMaxFrames = 1e7;
    std::vector<double> times;
    const Document& doc = document();
    double a = INFINITY, b = -INFINITY;
    if (doc.playback && std::isfinite(doc.playback->start) && std::isfinite(doc.playback->end) &&
        doc.playback->start <= doc.playback->end) {
        a = doc.playback->start;
        b = doc.playback->end;
    } else {
        for (std::size_t i = 0; i < evaluator_.layerCount(); ++i) {
            const std::vector<double>& k = evaluator_.layer(i).keyTimes();
            if (k.empty()) continue;
            a = std::min(a, std::floor(k.front()));
            b = std::max(b, std::ceil(k.back()));
        }
        if (!(a <= b) || !std::isfinite(a) || !std::isfinite(b)) return times;
    }
    for (double k = 0; k < kMaxFrames && a + k <= b; ++k) times.push_back(a + k);
    return times;
}

Frame frameAt(const Document& doc, double t, const RenderOptions& options) {
    return FrameBuilder(doc, options).frameAt(t);
}

}  // namespace vac
