// SPDX-License-Identifier: MIT
// The per-layer evaluator: cached spans, tangents and the interval index (spec 6.5, 6.12),
// vertex trajectories (6.6, 6.7) and edge curves (6.8, 6.9).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "eval/cycle_index.hpp"
#include "eval/sampling.hpp"
#include "eval/engine.hpp"

namespace vac {

const char* evalErrorName(EvalError e) noexcept {
    switch (e) {
        case EvalError::None: return "none";
        case EvalError::NotAlive: return "not-alive";
        case EvalError::BadReference: return "bad-reference";
        case EvalError::BadTime: return "bad-time";
        case EvalError::NoNodeAtTime: return "no-node-at-time";
        case EvalError::OpenOrbit: return "open-orbit";
        case EvalError::EmptyCycle: return "empty-cycle";
        case EvalError::NonFinite: return "non-finite";
    }
    return "unknown";
}

const char* evalErrorMessage(EvalError e) noexcept {
    switch (e) {
        case EvalError::None: return "none";
        case EvalError::NotAlive: return "the cell does not exist at this time";
        case EvalError::BadReference: return "a reference does not resolve to a cell of the right kind";
        case EvalError::BadTime: return "the times of the boundary are not increasing";
        case EvalError::NoNodeAtTime: return "no node of the animated cycle exists at this time";
        case EvalError::OpenOrbit: return "the next links do not return to the first node";
        case EvalError::EmptyCycle: return "the cycle has no node alive at this time";
        case EvalError::NonFinite: return "the evaluation gives a number that is not finite";
    }
    return "unknown";
}

namespace {

bool fail(EvalError* error, EvalError e) {
    if (error) *error = e;
    return false;
}

// |a| for finite a, +inf otherwise: a NaN must never vanish in a max().
double magnitude(double a) { return std::isfinite(a) ? std::fabs(a) : INFINITY; }
double magnitude(Vec2 p) { return std::max(magnitude(p.x), magnitude(p.y)); }
// Branch-free over the samples (this scan reads every sample of the layer): the bit
// patterns of |v| order like the numbers and every non-finite one lies above the finite
// ones, so three independent integer maxima give the largest |x|, |y|, width, or +inf.
std::uint64_t absBits(double v) {
    std::uint64_t b;
    std::memcpy(&b, &v, sizeof b);
    return b & 0x7FFFFFFFFFFFFFFFull;
}
double magnitude(const std::vector<Sample>& c) {
    constexpr std::uint64_t kInfBits = 0x7FF0000000000000ull;
    std::uint64_t mx = 0, my = 0, mw = 0;
    for (const Sample& s : c) {
        mx = std::max(mx, absBits(s.x));
        my = std::max(my, absBits(s.y));
        mw = std::max(mw, absBits(s.width));
    }
    std::uint64_t m = std::max(mx, std::max(my, mw));
    if (m >= kInfBits) return INFINITY;
    double v;
    std::memcpy(&v, &m, sizeof v);
    return v;
}

}  // namespace

EvalEngine::EvalEngine(const Layer& layer, EngineOptions options)
    : layer_(layer), options_(options), ownIndex_(layer), index_(ownIndex_) {
    build();
}

EvalEngine::EvalEngine(const Layer& layer, const IdIndex& index, EngineOptions options,
                       const std::vector<double>* keyEdgeMagnitudes)
    : layer_(layer), options_(options), index_(index) {
    if (keyEdgeMagnitudes && keyEdgeMagnitudes->size() == layer.keyEdges.size()) keyMagnitudes_ = keyEdgeMagnitudes;
    build();
}

double curveMagnitude(const std::vector<Sample>& curve) { return magnitude(curve); }

// Every per-layer structure in as few passes over the cells as possible: each pass also
// fills the spans of the cells it reads, while they are in cache.
void EvalEngine::build() {
    // The interval index reads the spans, so they are cached for it too.
    if (options_.cellCache || options_.timeIndex)
        for (CellKind k : {CellKind::InbetweenVertex, CellKind::InbetweenEdge, CellKind::InbetweenFace})
            spans_[k].resize(layer_.count(k));
    if (options_.timeIndex) collectDepthOrder();
    const double dtMax = buildTangents();
    layerEdgeBound_ = boundOfLayer(dtMax);
    if (options_.cellCache) inbetweenEdgeBound_.reserve(layer_.inbetweenEdges.size());
    for (std::uint32_t i = 0; i < layer_.inbetweenEdges.size(); ++i) {
        setSpan(CellKind::InbetweenEdge, i);
        if (options_.cellCache) inbetweenEdgeBound_.push_back(computeEdgeBound(layer_.inbetweenEdges[i]));
    }
    for (std::uint32_t i = 0; i < layer_.inbetweenFaces.size(); ++i) setSpan(CellKind::InbetweenFace, i);
    if (options_.cellCache) indexAnimatedCycles();
    if (options_.timeIndex) buildTimeIndex();
}

// A no-op when spans are not cached (span() then computes them when asked).
void EvalEngine::setSpan(CellKind k, std::uint32_t i) {
    if (i < spans_[k].size()) spans_[k][i] = timeSpan(layer_, index_, CellRef{k, i});
}

// Only cellsAt() needs the depth order; a cell listed twice keeps its first place.
void EvalEngine::collectDepthOrder() {
    PerKind<std::vector<std::uint8_t>> seen;
    for (CellKind k : kCellKinds) seen[k].assign(layer_.count(k), 0);
    byDepth_.reserve(layer_.order.size());
    for (CellRef r : layer_.order) {
        if (!layer_.contains(r)) continue;
        auto& d = seen[r.kind][r.index];
        if (d) continue;
        d = 1;
        byDepth_.push_back(r);
    }
}

// Tangents (6.5): every inbetween vertex adds its slope to both of its key vertices, which
// take the mean. Returns the longest inbetween vertex's duration, for layerEdgeBound().
double EvalEngine::buildTangents() {
    const Layer& layer = layer_;
    tangents_.assign(layer.keyVertices.size(), Vec2{});
    std::vector<std::uint32_t> count(layer.keyVertices.size(), 0);
    double dtMax = 0.0;
    for (std::uint32_t i = 0; i < layer.inbetweenVertices.size(); ++i) {
        setSpan(CellKind::InbetweenVertex, i);
        const InbetweenVertex& iv = layer.inbetweenVertices[i];
        auto a = index_.find(iv.before), b = index_.find(iv.after);
        if (!a || !b || a->kind != CellKind::KeyVertex || b->kind != CellKind::KeyVertex) continue;
        const KeyVertex& va = layer.keyVertices[a->index];
        const KeyVertex& vb = layer.keyVertices[b->index];
        double dt = vb.time - va.time;
        if (!(dt > 0.0)) continue;
        dtMax = std::max(dtMax, magnitude(dt));
        if (a->index == b->index) continue;
        Vec2 slope{(vb.position.x - va.position.x) / dt, (vb.position.y - va.position.y) / dt};
        for (std::uint32_t k : {a->index, b->index}) {
            tangents_[k].x += slope.x;
            tangents_[k].y += slope.y;
            ++count[k];
        }
    }
    for (std::size_t k = 0; k < tangents_.size(); ++k)
        if (count[k] > 1) {
            tangents_[k].x /= count[k];
            tangents_[k].y /= count[k];
        }
    return dtMax;
}

// layerEdgeBound(), from the tangents and the largest positions and key-edge samples (the
// key edges' magnitudes are cached on the way, unless the caller gave them).
double EvalEngine::boundOfLayer(double dtMax) {
    const Layer& layer = layer_;
    double tangentMax = 0.0, positionMax = 0.0, keyEdgeMax = 0.0;
    for (std::size_t k = 0; k < tangents_.size(); ++k) {
        tangentMax = std::max(tangentMax, magnitude(tangents_[k]));
        positionMax = std::max(positionMax, magnitude(layer.keyVertices[k].position));
    }
    if (keyMagnitudes_) {
        for (double m : *keyMagnitudes_) keyEdgeMax = std::max(keyEdgeMax, m);
    } else {
        if (options_.cellCache) keyEdgeMagnitude_.reserve(layer.keyEdges.size());
        for (std::size_t i = 0; i < layer.keyEdges.size(); ++i) {
            double m = magnitude(layer.keyEdges[i].curve);
            keyEdgeMax = std::max(keyEdgeMax, m);
            if (options_.cellCache) keyEdgeMagnitude_.push_back(m);
        }
        if (options_.cellCache) keyMagnitudes_ = &keyEdgeMagnitude_;
    }
    // Every term of vertexBound() and computeEdgeBound() is at most its layer-wide maximum,
    // and rounded sums and products of non-negative numbers grow with their operands, so the
    // same expression of the maxima bounds every edge's edgeBound() (6.14).
    double sides = std::max(positionMax, keyEdgeMax);
    double motion = magnitude(Vec2{dtMax * tangentMax, 0.0});
    double vertices = positionMax + positionMax + motion + motion;
    double bound = std::max(sides, 3.0 * sides + 2.0 * vertices);
    return std::isnan(bound) ? INFINITY : bound;
}

void EvalEngine::indexAnimatedCycles() {
    for (const InbetweenFace& f : layer_.inbetweenFaces)
        for (const AnimatedCycle& c : f.cycles) {
            cycleSlot_.emplace(&c, cycleIndex_.size());
            cycleIndex_.push_back(std::make_unique<detail::CycleIndex>());
            detail::buildCycleIndex(*this, c, *cycleIndex_.back());
        }
}

// The key cells sorted by time and the inbetween cells' open spans in an interval tree, both
// naming cells by their depth position so that cellsAt() returns them in depth order.
void EvalEngine::buildTimeIndex() {
    for (std::uint32_t pos = 0; pos < byDepth_.size(); ++pos) {
        CellRef r = byDepth_[pos];
        auto s = span(r);
        if (!s) continue;
        // A time that is not a number is never t (and would break the ordering).
        if (isKey(r.kind)) {
            if (!std::isnan(s->first)) keyIndex_.emplace_back(s->first, pos);
        } else if (s->first < s->last) intervals_.push_back(Interval{s->first, s->last, pos});
    }
    std::sort(keyIndex_.begin(), keyIndex_.end());
    std::sort(intervals_.begin(), intervals_.end(), [](const Interval& a, const Interval& b) {
        return a.first < b.first || (a.first == b.first && a.pos < b.pos);
    });
    maxLast_.assign(intervals_.size(), 0.0);
    buildIntervalTree(0, intervals_.size());
    keyTimes_ = vac::keyTimes(layer_);
}

EvalEngine::~EvalEngine() = default;

// Implicit balanced tree over the intervals sorted by start: the node of [lo, hi) is its
// middle element and stores the largest end in [lo, hi).
void EvalEngine::buildIntervalTree(std::size_t lo, std::size_t hi) {
    if (lo >= hi) return;
    std::size_t mid = lo + (hi - lo) / 2;
    buildIntervalTree(lo, mid);
    buildIntervalTree(mid + 1, hi);
    double m = intervals_[mid].last;
    if (lo < mid) m = std::max(m, maxLast_[lo + (mid - lo) / 2]);
    if (mid + 1 < hi) m = std::max(m, maxLast_[mid + 1 + (hi - mid - 1) / 2]);
    maxLast_[mid] = m;
}

void EvalEngine::stab(std::size_t lo, std::size_t hi, double t, std::vector<std::uint32_t>& out) const {
    while (lo < hi) {
        std::size_t mid = lo + (hi - lo) / 2;
        if (!(maxLast_[mid] > t)) return;  // everything here ends at or before t
        const Interval& iv = intervals_[mid];
        stab(lo, mid, t, out);
        if (!(iv.first < t)) return;  // iv and everything right of it starts at or after t
        if (t < iv.last) out.push_back(iv.pos);
        lo = mid + 1;
    }
}

std::optional<TimeSpan> EvalEngine::span(CellRef ref) const {
    if (isKey(ref.kind)) {
        if (!layer_.contains(ref)) return std::nullopt;
        double t = ref.kind == CellKind::KeyVertex ? layer_.keyVertices[ref.index].time
                   : ref.kind == CellKind::KeyEdge ? layer_.keyEdges[ref.index].time
                                                   : layer_.keyFaces[ref.index].time;
        return TimeSpan{t, t};
    }
    const auto& v = spans_[ref.kind];
    if (ref.index < v.size()) return v[ref.index];
    if (!layer_.contains(ref) || options_.cellCache || options_.timeIndex) return std::nullopt;
    return timeSpan(layer_, index_, ref);  // no cache: the same computation, when asked
}

bool EvalEngine::aliveAt(CellRef ref, double t) const {
    auto s = span(ref);
    if (!s) return false;
    if (isKey(ref.kind)) return t == s->first;
    return s->first < t && t < s->last;
}

std::vector<CellRef> EvalEngine::cellsAt(double t) const {
    std::vector<CellRef> out;
    if (!std::isfinite(t)) return out;
    std::vector<std::uint32_t> pos;
    if (!options_.timeIndex) {  // a scan of the depth order, each cell at its first place
        PerKind<std::vector<std::uint8_t>> seen;
        for (CellKind k : kCellKinds) seen[k].assign(layer_.count(k), 0);
        for (CellRef r : layer_.order) {
            if (!layer_.contains(r) || seen[r.kind][r.index]) continue;
            seen[r.kind][r.index] = 1;
            if (aliveAt(r, t)) out.push_back(r);
        }
        return out;
    }
    auto range = std::equal_range(keyIndex_.begin(), keyIndex_.end(), std::make_pair(t, 0u),
                                  [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto it = range.first; it != range.second; ++it) pos.push_back(it->second);
    stab(0, intervals_.size(), t, pos);
    std::sort(pos.begin(), pos.end());
    out.reserve(pos.size());
    for (std::uint32_t p : pos) out.push_back(byDepth_[p]);
    return out;
}

Vec2 EvalEngine::tangent(CellRef keyVertex) const {
    if (keyVertex.kind != CellKind::KeyVertex || keyVertex.index >= tangents_.size()) return Vec2{};
    return tangents_[keyVertex.index];
}

std::optional<Vec2> EvalEngine::vertexPosition(CellRef v, double t, EvalError* error) const {
    if (v.kind == CellKind::KeyVertex) {
        if (v.index >= layer_.keyVertices.size()) return fail(error, EvalError::BadReference), std::nullopt;
        return layer_.keyVertices[v.index].position;
    }
    if (v.kind != CellKind::InbetweenVertex || v.index >= layer_.inbetweenVertices.size()) {
        fail(error, EvalError::BadReference);
        return std::nullopt;
    }
    const InbetweenVertex& iv = layer_.inbetweenVertices[v.index];
    auto a = index_.find(iv.before), b = index_.find(iv.after);
    if (!a || !b || a->kind != CellKind::KeyVertex || b->kind != CellKind::KeyVertex) {
        fail(error, EvalError::BadReference);
        return std::nullopt;
    }
    const KeyVertex& ka = layer_.keyVertices[a->index];
    const KeyVertex& kb = layer_.keyVertices[b->index];
    double dt = kb.time - ka.time;
    if (!(dt > 0.0)) {
        fail(error, EvalError::BadTime);
        return std::nullopt;
    }
    // Cubic Hermite in u = (t - t1) / (t2 - t1) with tangents scaled by dt (6.6).
    double u = (t - ka.time) / dt;
    if (!(u > 0.0)) return ka.position;
    if (u >= 1.0) return kb.position;
    double u2 = u * u, u3 = u2 * u;
    double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
    Vec2 m1 = tangents_[a->index], m2 = tangents_[b->index];
    return Vec2{h00 * ka.position.x + h10 * dt * m1.x + h01 * kb.position.x + h11 * dt * m2.x,
                h00 * ka.position.y + h10 * dt * m1.y + h01 * kb.position.y + h11 * dt * m2.y};
}

std::optional<VertexAt> EvalEngine::animatedVertexAt(const AnimatedVertex& av, double t, EvalError* error) const {
    if (av.vertices.empty()) {
        fail(error, EvalError::BadReference);
        return std::nullopt;
    }
    auto keyAt = [&](Id id) -> std::optional<VertexAt> {
        auto r = index_.find(id);
        if (!r || r->kind != CellKind::KeyVertex) return std::nullopt;
        return VertexAt{id, layer_.keyVertices[r->index].position};
    };
    for (std::size_t j = 0; j < av.vertices.size(); ++j) {
        auto r = index_.find(av.vertices[j]);
        if (!r || r->kind != CellKind::InbetweenVertex) break;
        auto s = span(*r);
        if (!s) break;
        const InbetweenVertex& iv = layer_.inbetweenVertices[r->index];
        bool last = j + 1 == av.vertices.size();
        if (t == s->last || (last && t > s->last)) {
            if (auto k = keyAt(iv.after)) return k;
            break;
        }
        if (t < s->last) {
            if (!(t > s->first)) {
                if (auto k = keyAt(iv.before)) return k;
                break;
            }
            auto p = vertexPosition(*r, t, error);
            if (!p) return std::nullopt;
            return VertexAt{iv.id, *p};
        }
    }
    fail(error, EvalError::BadReference);
    return std::nullopt;
}

namespace {

// A path or cycle resolved to key edge curves (6.3).
struct Resolved {
    bool vertex = false;
    Vec2 position;
    double time = 0.0;
    std::vector<detail::Piece> pieces;
    detail::Chain chain;
};

bool resolveChain(const Layer& layer, const IdIndex& index, const std::vector<Halfedge>& hs, Id vertex, Resolved& out) {
    if (hs.empty()) {
        auto r = index.find(vertex);
        if (!r || r->kind != CellKind::KeyVertex) return false;
        out.vertex = true;
        out.position = layer.keyVertices[r->index].position;
        out.time = layer.keyVertices[r->index].time;
        return true;
    }
    for (std::size_t k = 0; k < hs.size(); ++k) {
        auto r = index.find(hs[k].edge);
        if (!r || r->kind != CellKind::KeyEdge) return false;
        const KeyEdge& e = layer.keyEdges[r->index];
        if (k == 0) out.time = e.time;
        out.pieces.push_back(detail::Piece{&e.curve, hs[k].forward});
    }
    detail::buildChain(out.pieces, out.chain);
    return true;
}

double lerp(double a, double b, double u) { return (1.0 - u) * a + u * b; }

void sampleSide(const Resolved& r, bool closed, double s0, std::size_t n, std::vector<Sample>& out) {
    if (r.vertex) {
        out.assign(n, Sample{r.position.x, r.position.y, 0.0});
        return;
    }
    if (closed) detail::sampleClosed(r.chain, s0, n, out);
    else detail::sampleOpen(r.chain, n, out);
}

}  // namespace

struct EvalAccess {
    // Both sides of an inbetween edge, resolved, and its sample count.
    static bool sides(const EvalEngine& ev, const InbetweenEdge& e, Resolved& b, Resolved& a, std::size_t& n,
                      EvalError* error) {
        const Layer& l = ev.layer_;
        bool ok = e.closed ? resolveChain(l, ev.index_, e.beforeCycle.halfedges, e.beforeCycle.vertex, b) &&
                                 resolveChain(l, ev.index_, e.afterCycle.halfedges, e.afterCycle.vertex, a)
                           : resolveChain(l, ev.index_, e.beforePath.halfedges, e.beforePath.vertex, b) &&
                                 resolveChain(l, ev.index_, e.afterPath.halfedges, e.afterPath.vertex, a);
        if (!ok) return fail(error, EvalError::BadReference);
        if (!(b.time < a.time)) return fail(error, EvalError::BadTime);
        double lMax = std::max(b.chain.length(), a.chain.length());
        n = detail::sampleCountFor(lMax, ev.options_.ds, e.closed ? 4 : 2, ev.options_.maxSamples);
        return true;
    }
};

namespace {

// The magnitude and time of one side of an inbetween edge, resolved as resolveChain does.
template <class KeyMagnitude>
bool sideBound(const Layer& layer, const IdIndex& index, const KeyMagnitude& keyMagnitude,
               const std::vector<Halfedge>& hs, Id vertex, double& bound, double& time) {
    bound = 0.0;
    if (hs.empty()) {
        auto r = index.find(vertex);
        if (!r || r->kind != CellKind::KeyVertex) return false;
        bound = magnitude(layer.keyVertices[r->index].position);
        time = layer.keyVertices[r->index].time;
        return true;
    }
    for (std::size_t k = 0; k < hs.size(); ++k) {
        auto r = index.find(hs[k].edge);
        if (!r || r->kind != CellKind::KeyEdge) return false;
        if (k == 0) time = layer.keyEdges[r->index].time;
        bound = std::max(bound, keyMagnitude(r->index));
    }
    return true;
}

}  // namespace

// Proven evaluable at every t of its span when its references resolve, it has a span and
// increasing times. The cubic Hermite basis functions are bounded by 1 in absolute value on
// [0, 1], so |p(t)| <= |p1| + |p2| + |dt m1| + |dt m2|.
std::optional<double> EvalEngine::vertexBound(CellRef ref) const {
    if (ref.kind == CellKind::KeyVertex && ref.index < layer_.keyVertices.size())
        return magnitude(layer_.keyVertices[ref.index].position);
    if (ref.kind != CellKind::InbetweenVertex || ref.index >= layer_.inbetweenVertices.size() || !span(ref))
        return std::nullopt;
    const InbetweenVertex& iv = layer_.inbetweenVertices[ref.index];
    auto a = index_.find(iv.before), b = index_.find(iv.after);
    if (!a || !b || a->kind != CellKind::KeyVertex || b->kind != CellKind::KeyVertex) return std::nullopt;
    const KeyVertex& ka = layer_.keyVertices[a->index];
    const KeyVertex& kb = layer_.keyVertices[b->index];
    double dt = kb.time - ka.time;
    if (!(dt > 0.0)) return std::nullopt;
    Vec2 m1 = tangents_[a->index], m2 = tangents_[b->index];
    return magnitude(ka.position) + magnitude(kb.position) + magnitude(Vec2{dt * m1.x, dt * m1.y}) +
           magnitude(Vec2{dt * m2.x, dt * m2.y});
}

// Proven evaluable at every t exactly when animatedVertexAt cannot fail: every inbetween
// vertex is (vertexBound).
std::optional<double> EvalEngine::animatedVertexBound(const AnimatedVertex& av) const {
    if (av.vertices.empty()) return std::nullopt;
    double bound = 0.0;
    for (Id id : av.vertices) {
        auto r = index_.find(id);
        if (!r || r->kind != CellKind::InbetweenVertex) return std::nullopt;
        auto b = vertexBound(*r);
        if (!b) return std::nullopt;
        bound = std::max(bound, *b);
    }
    return bound;
}

// Blends are convex (|S_i| <= S for sides of magnitude S) and the warp moves a sample by at
// most |Ps - S_0| + |Pe - S_(N-1)| <= 2 (V + S) for vertices of magnitude V: 3 S + 2 V.
std::optional<double> EvalEngine::edgeBound(CellRef ref) const {
    if (ref.kind == CellKind::KeyEdge && ref.index < layer_.keyEdges.size()) return keyMagnitude(ref.index);
    if (ref.kind != CellKind::InbetweenEdge || ref.index >= layer_.inbetweenEdges.size()) return std::nullopt;
    if (options_.cellCache) return inbetweenEdgeBound_[ref.index];
    return computeEdgeBound(layer_.inbetweenEdges[ref.index]);
}

bool EvalEngine::provenFinite(CellRef ref) const {
    if (layerEdgeBound_ < kSafeMagnitude) {
        // Every existing edgeBound() is below it: only whether it exists is left, which does
        // not depend on the curves' magnitudes (they are not scanned).
        if (ref.kind == CellKind::KeyEdge) return ref.index < layer_.keyEdges.size();
        if (ref.kind != CellKind::InbetweenEdge || ref.index >= layer_.inbetweenEdges.size()) return false;
        if (options_.cellCache) return inbetweenEdgeBound_[ref.index].has_value();
        return computeEdgeBound(layer_.inbetweenEdges[ref.index], false).has_value();
    }
    auto bound = edgeBound(ref);
    return bound && *bound < kSafeMagnitude;
}

double EvalEngine::keyMagnitude(std::uint32_t i) const {
    return keyMagnitudes_ ? (*keyMagnitudes_)[i] : magnitude(layer_.keyEdges[i].curve);
}

std::optional<double> EvalEngine::computeEdgeBound(const InbetweenEdge& e, bool curves) const {
    double sb = 0.0, sa = 0.0, tb = 0.0, ta = 0.0;
    auto km = [this, curves](std::uint32_t i) { return curves ? keyMagnitude(i) : 0.0; };
    bool ok = e.closed ? sideBound(layer_, index_, km, e.beforeCycle.halfedges, e.beforeCycle.vertex, sb, tb) &&
                             sideBound(layer_, index_, km, e.afterCycle.halfedges, e.afterCycle.vertex, sa, ta)
                       : sideBound(layer_, index_, km, e.beforePath.halfedges, e.beforePath.vertex, sb, tb) &&
                             sideBound(layer_, index_, km, e.afterPath.halfedges, e.afterPath.vertex, sa, ta);
    if (!ok || !(tb < ta)) return std::nullopt;
    double sides = std::max(sb, sa);
    if (e.closed) return sides;
    auto vs = animatedVertexBound(e.start), ve = animatedVertexBound(e.end);
    if (!vs || !ve) return std::nullopt;
    return 3.0 * sides + 2.0 * std::max(*vs, *ve);
}

// The first and last points edgeCurve(edge, t) gives, for an edge whose edgeBound() is
// below kSafeMagnitude (the caller checks it); false means "sample it". Bit-identical to the
// full evaluation: open inbetween edges end exactly at their animated vertices (6.8.3), a
// closed one starts and ends at its blended sample 0 (6.9).
bool EvalEngine::exactEnds(CellRef ref, double t, Vec2& first, Vec2& last) const {
    if (ref.kind == CellKind::InbetweenEdge && !layer_.inbetweenEdges[ref.index].closed) {
        const InbetweenEdge& e = layer_.inbetweenEdges[ref.index];
        auto vs = animatedVertexAt(e.start, t), ve = animatedVertexAt(e.end, t);
        if (!vs || !ve) return false;
        first = vs->position;
        last = ve->position;
        return true;
    }
    detail::FixedEnds f;
    return fixedEnds(ref, f) && detail::endsAt(f, t, first, last);
}

// What exactEnds() reads of a key edge or a closed inbetween edge: nothing depends on t but
// the blend of the two sample 0s.
bool EvalEngine::fixedEnds(CellRef ref, detail::FixedEnds& out) const {
    if (ref.kind == CellKind::KeyEdge) {
        const auto& c = layer_.keyEdges[ref.index].curve;
        if (c.empty()) return false;
        out.closed = false;
        out.first = Vec2{c.front().x, c.front().y};
        out.last = Vec2{c.back().x, c.back().y};
        return true;
    }
    const InbetweenEdge& e = layer_.inbetweenEdges[ref.index];
    Sample p, q;
    if (!e.closed || !closedStart(e.beforeCycle, p, out.tb) || !closedStart(e.afterCycle, q, out.ta)) return false;
    out.closed = true;
    out.first = Vec2{p.x, p.y};
    out.last = Vec2{q.x, q.y};
    return true;
}

namespace detail {

bool endsAt(const FixedEnds& f, double t, Vec2& first, Vec2& last) {
    if (!f.closed) {
        first = f.first;
        last = f.last;
        return true;
    }
    double u = (t - f.tb) / (f.ta - f.tb);
    if (!(u > 0.0)) u = 0.0;
    if (u > 1.0) u = 1.0;
    first = last = Vec2{lerp(f.first.x, f.last.x, u), lerp(f.first.y, f.last.y, u)};
    return true;
}

}  // namespace detail

// Sample 0 of one side of a closed inbetween edge (6.3, 6.9) and the side's time. At a whole
// s0 it is the chain's first point, found without building the chain.
bool EvalEngine::closedStart(const Cycle& side, Sample& out, double& time) const {
    double s0 = std::isfinite(side.s0) ? side.s0 : 0.0;
    if (side.isVertex() || s0 != std::floor(s0)) {
        Resolved r;
        if (!resolveChain(layer_, index_, side.halfedges, side.vertex, r)) return false;
        out = r.vertex ? Sample{r.position.x, r.position.y, 0.0} : detail::closedSample(r.chain, s0, 0, 2);
        time = r.time;
        return true;
    }
    out = Sample{};
    bool found = false;
    for (std::size_t k = 0; k < side.halfedges.size(); ++k) {
        auto e = index_.find(side.halfedges[k].edge);
        if (!e || e->kind != CellKind::KeyEdge) return false;
        const auto& c = layer_.keyEdges[e->index].curve;
        if (k == 0) time = layer_.keyEdges[e->index].time;
        if (found || c.empty()) continue;
        out = side.halfedges[k].forward ? c.front() : c.back();
        found = true;
    }
    return true;
}

std::size_t EvalEngine::sampleCount(CellRef ref) const {
    if (ref.kind != CellKind::InbetweenEdge || ref.index >= layer_.inbetweenEdges.size()) return 0;
    Resolved b, a;
    std::size_t n = 0;
    if (!EvalAccess::sides(*this, layer_.inbetweenEdges[ref.index], b, a, n, nullptr)) return 0;
    return n;
}

bool EvalEngine::edgeCurve(CellRef ref, double t, std::vector<Sample>& out, EvalError* error) const {
    out.clear();
    if (ref.kind == CellKind::KeyEdge && ref.index < layer_.keyEdges.size()) {
        out = layer_.keyEdges[ref.index].curve;
        return true;
    }
    if (ref.kind != CellKind::InbetweenEdge || ref.index >= layer_.inbetweenEdges.size())
        return fail(error, EvalError::BadReference);
    const InbetweenEdge& e = layer_.inbetweenEdges[ref.index];
    Resolved b, a;
    std::size_t n = 0;
    if (!EvalAccess::sides(*this, e, b, a, n, error)) return false;
    double u = (t - b.time) / (a.time - b.time);
    if (!(u > 0.0)) u = 0.0;
    if (u > 1.0) u = 1.0;
    std::vector<Sample> sb, sa;
    sampleSide(b, e.closed, e.beforeCycle.s0, n, sb);
    sampleSide(a, e.closed, e.afterCycle.s0, n, sa);
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        // Widths (6.8.4): a side reduced to a vertex takes the other side's widths.
        double w = b.vertex && !a.vertex   ? sa[i].width
                   : a.vertex && !b.vertex ? sb[i].width
                                           : lerp(sb[i].width, sa[i].width, u);
        out[i] = Sample{lerp(sb[i].x, sa[i].x, u), lerp(sb[i].y, sa[i].y, u), w};
    }
    if (e.closed) {
        out.back() = out.front();
        return true;
    }
    // Linear warp onto the animated vertices (6.8.3), then exact ends.
    auto vs = animatedVertexAt(e.start, t, error);
    auto ve = animatedVertexAt(e.end, t, error);
    if (!vs || !ve) return false;
    double dsx = vs->position.x - out.front().x, dsy = vs->position.y - out.front().y;
    double dex = ve->position.x - out.back().x, dey = ve->position.y - out.back().y;
    for (std::size_t i = 0; i < n; ++i) {
        double v = static_cast<double>(i) / static_cast<double>(n - 1);
        out[i].x += (1.0 - v) * dsx + v * dex;
        out[i].y += (1.0 - v) * dsy + v * dey;
    }
    out.front().x = vs->position.x;
    out.front().y = vs->position.y;
    out.back().x = ve->position.x;
    out.back().y = ve->position.y;
    return true;
}

// --- vac::Evaluator: the public face of the engine -------------------------------------------

namespace {

EvalStatus statusOf(bool ok, EvalError e) {
    // An engine query that fails always says why; the fallback keeps a failure a failure.
    if (ok) return EvalStatus{};
    return EvalStatus{e == EvalError::None ? EvalError::BadReference : e};
}

// The public queries promise finite results (6.14.1: anything else is invalid input).
bool finite(Vec2 p) { return std::isfinite(p.x) && std::isfinite(p.y); }
bool finite(const std::vector<Sample>& c) { return magnitude(c) < INFINITY; }
bool finite(const std::vector<FaceCycle>& cycles) {
    for (const FaceCycle& c : cycles)
        for (Vec2 p : c.points)
            if (!finite(p)) return false;
    return true;
}
EvalStatus checked(EvalStatus s, bool isFinite) { return s.ok() && !isFinite ? EvalStatus{EvalError::NonFinite} : s; }

}  // namespace

Evaluator::Evaluator(const Layer& layer, EvalOptions options) : impl_(std::make_unique<Impl>(layer, options)) {}
Evaluator::~Evaluator() = default;

const Layer& Evaluator::layer() const noexcept { return impl_->engine.layer(); }
const EvalOptions& Evaluator::options() const noexcept { return impl_->engine.options(); }
std::optional<TimeSpan> Evaluator::timeSpan(CellRef ref) const {
    if (!impl_->engine.layer().contains(ref)) return std::nullopt;
    return impl_->engine.span(ref);
}
bool Evaluator::existsAt(CellRef ref, double t) const {
    return impl_->engine.layer().contains(ref) && impl_->engine.aliveAt(ref, t);
}
std::vector<CellRef> Evaluator::cellsAt(double t) const { return impl_->engine.cellsAt(t); }
const std::vector<double>& Evaluator::keyTimes() const noexcept { return impl_->engine.keyTimes(); }

EvalStatus Evaluator::vertexPosition(CellRef vertex, double t, Vec2& out) const {
    EvalError e = EvalError::None;
    std::optional<Vec2> p = impl_->engine.vertexPosition(vertex, t, &e);
    if (p) out = *p;
    return checked(statusOf(p.has_value(), e), !p || finite(*p));
}

EvalStatus Evaluator::edgeCurve(CellRef edge, double t, std::vector<Sample>& out) const {
    EvalError e = EvalError::None;
    bool ok = impl_->engine.edgeCurve(edge, t, out, &e);
    return checked(statusOf(ok, e), !ok || finite(out));
}

EvalStatus Evaluator::faceCycles(CellRef face, double t, std::vector<FaceCycle>& out) const {
    EvalError e = EvalError::None;
    bool ok = impl_->engine.faceCycles(face, t, out, &e);
    // The engine's polygons close implicitly (6.10.3); the public convention repeats the
    // first point, as closed edge curves do.
    if (ok)
        for (FaceCycle& c : out)
            if (c.kind != CycleKind::Steiner && !c.points.empty()) c.points.push_back(c.points.front());
    return checked(statusOf(ok, e), !ok || finite(out));
}

}  // namespace vac
