// SPDX-License-Identifier: MIT
// Cycles of faces at time t: key cycles (6.3) and animated cycles walked with the
// time-resolved next function (6.10). Every walk is bounded by the node count.
#include <algorithm>
#include <cmath>
#include <utility>

#include "eval/cycle_index.hpp"
#include "eval/distance.hpp"
#include "eval/engine.hpp"

namespace vac {

namespace {

bool fail(EvalError* error, EvalError e) {
    if (error) *error = e;
    return false;
}

using detail::distance;
Vec2 pos(const Sample& s) { return Vec2{s.x, s.y}; }

// Appends an oriented curve minus its last point; returns its first and last points.
void appendPiece(const std::vector<Sample>& c, bool forward, std::vector<Vec2>& pts, Vec2& first, Vec2& last) {
    std::size_t n = c.size();
    first = pos(forward ? c.front() : c.back());
    last = pos(forward ? c.back() : c.front());
    for (std::size_t k = 0; k + 1 < n; ++k) pts.push_back(pos(forward ? c[k] : c[n - 1 - k]));
}

}  // namespace

bool keyCycleOf(const Layer& layer, const IdIndex& index, const Cycle& cycle, FaceCycle& out, EvalError* error) {
    out.kind = CycleKind::NonSimple;  // as FaceCycle{}, keeping the storage
    out.halfedges.clear();
    out.vertex = 0;
    out.points.clear();
    out.maxGap = 0.0;
    if (cycle.isVertex()) {
        auto r = index.find(cycle.vertex);
        if (!r || r->kind != CellKind::KeyVertex) return fail(error, EvalError::BadReference);
        out.kind = CycleKind::Steiner;
        out.vertex = cycle.vertex;
        out.points.push_back(layer.keyVertices[r->index].position);
        return true;
    }
    // The gaps at the junctions, end of piece i to start of piece i + 1, the last piece to
    // the first included; pieces without samples have no ends.
    bool anyPiece = false;
    Vec2 firstStart, previousEnd;
    bool allClosed = true;
    for (const Halfedge& h : cycle.halfedges) {
        auto r = index.find(h.edge);
        if (!r || r->kind != CellKind::KeyEdge) return fail(error, EvalError::BadReference);
        const KeyEdge& e = layer.keyEdges[r->index];
        allClosed = allClosed && e.closed;
        out.halfedges.push_back(h);
        if (e.curve.empty()) continue;
        Vec2 a, b;
        appendPiece(e.curve, h.forward, out.points, a, b);
        if (anyPiece) out.maxGap = std::max(out.maxGap, distance(previousEnd, a));
        else firstStart = a;
        anyPiece = true;
        previousEnd = b;
    }
    if (anyPiece) out.maxGap = std::max(out.maxGap, distance(previousEnd, firstStart));
    out.kind = allClosed ? CycleKind::Simple : CycleKind::NonSimple;
    return true;
}

bool EvalEngine::keyCycle(const Cycle& cycle, FaceCycle& out, EvalError* error) const {
    return keyCycleOf(layer_, index_, cycle, out, error);
}

namespace detail {

long CycleIndex::find(NodeLabel l) const {
    if (l == kNullLabel) return -1;
    auto it = std::lower_bound(labels.begin(), labels.end(), std::make_pair(l, 0u),
                               [](const auto& a, const auto& b) { return a.first < b.first; });
    if (it == labels.end() || it->first != l) return -1;
    return static_cast<long>(it->second);
}

void buildCycleIndex(const EvalEngine& ev, const AnimatedCycle& cycle, CycleIndex& out) {
    const auto& nodes = cycle.nodes;
    out.labels.clear();
    out.labels.reserve(nodes.size());
    for (std::uint32_t i = 0; i < nodes.size(); ++i) out.labels.emplace_back(nodes[i].label, i);
    std::stable_sort(out.labels.begin(), out.labels.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    out.view.assign(nodes.size(), NodeView{});
    out.resolved = true;
    for (std::size_t i = 0; i < nodes.size(); ++i) {
        auto r = ev.index().find(nodes[i].cell);
        std::optional<TimeSpan> sp;
        if (r && r->kind != CellKind::KeyFace && r->kind != CellKind::InbetweenFace) sp = ev.span(*r);
        if (!sp) {
            out.resolved = false;
            continue;
        }
        NodeView& v = out.view[i];
        v.cell = *r;
        v.span = *sp;
        v.ok = true;
        v.isVertex = spatialDimension(r->kind) == 0;
        v.proven = !v.isVertex && ev.provenFinite(*r);
        // An open inbetween edge's ends move with its animated vertices; others are fixed.
        bool moving = r->kind == CellKind::InbetweenEdge && !ev.layer().inbetweenEdges[r->index].closed;
        v.fixed = v.proven && !moving && ev.fixedEnds(*r, v.ends);
    }
    // The chains 6.10.1 can walk from n0, each at most K nodes long; monotone when every
    // step goes strictly on in time (spans touch at most at one key time).
    auto chain = [&](bool after, std::vector<std::uint32_t>& c, bool& monotone) {
        c.clear();
        monotone = out.resolved && !nodes.empty();
        if (nodes.empty()) return;
        long n = 0;
        for (std::size_t steps = 0; steps < nodes.size(); ++steps) {
            long m = out.find(after ? nodes[n].after : nodes[n].before);
            if (m < 0) return;
            const TimeSpan& a = out.view[n].span;
            const TimeSpan& b = out.view[m].span;
            if (!(after ? a.last <= b.first && a.first < b.last : b.last <= a.first && b.first < a.last))
                monotone = false;
            c.push_back(static_cast<std::uint32_t>(m));
            n = m;
        }
        monotone = false;  // longer than the node count: the links loop
    };
    chain(true, out.afterChain, out.afterMonotone);
    chain(false, out.beforeChain, out.beforeMonotone);
}

}  // namespace detail

bool EvalEngine::animatedCycleAt(const AnimatedCycle& cycle, double t, FaceCycle& out, detail::WalkScratch& scratch,
                                 EvalError* error) const {
    return walkAnimatedCycle(cycle, t, out, scratch, error, Walk::Full);
}

bool EvalEngine::animatedCycleCells(const AnimatedCycle& cycle, double t, FaceCycle& out, detail::WalkScratch& scratch,
                                    EvalError* error) const {
    return walkAnimatedCycle(cycle, t, out, scratch, error, Walk::Cells);
}

bool EvalEngine::animatedCycleJunctions(const AnimatedCycle& cycle, double t, FaceCycle& out,
                                        detail::WalkScratch& scratch, EvalError* error) const {
    return walkAnimatedCycle(cycle, t, out, scratch, error, Walk::Junctions);
}

void EvalEngine::prepareCycle(const AnimatedCycle& cycle, detail::CycleIndex& out) const {
    detail::buildCycleIndex(*this, cycle, out);
}

bool EvalEngine::animatedCycleJunctions(const AnimatedCycle& cycle, const detail::CycleIndex& prepared, double t,
                                        FaceCycle& out, detail::WalkScratch& scratch, EvalError* error) const {
    return walkIndexed(cycle, prepared, t, out, scratch, error, Walk::Junctions);
}

bool EvalEngine::walkAnimatedCycle(const AnimatedCycle& cycle, double t, FaceCycle& out, detail::WalkScratch& scratch,
                                   EvalError* error, Walk mode) const {
    auto it = cycleSlot_.find(&cycle);
    if (it != cycleSlot_.end()) return walkIndexed(cycle, *cycleIndex_[it->second], t, out, scratch, error, mode);
    detail::CycleIndex ci;
    detail::buildCycleIndex(*this, cycle, ci);
    return walkIndexed(cycle, ci, t, out, scratch, error, mode);
}

namespace {

// The node tests of 6.10 at one time t over an indexed cycle: alive at t, or on the far
// side of t (the walk to the node alive at t goes back in time from it).
struct NodesAt {
    const detail::CycleIndex& ci;
    double t;
    bool alive(long i) const {
        if (i < 0) return false;
        const TimeSpan& s = ci.view[i].span;
        return isKey(ci.view[i].cell.kind) ? t == s.first : s.first < t && t < s.last;
    }
    bool afterT(long i) const {
        const TimeSpan& s = ci.view[i].span;
        return isKey(ci.view[i].cell.kind) ? s.first > t : s.first >= t;
    }
};

// 6.10.1: the node alive at t, walking before/after from the starting node; along a monotone
// chain the first node that is not on the far side of t is the walk's answer. -1 for none.
long startNode(const AnimatedCycle& cycle, const NodesAt& at) {
    const auto& nodes = cycle.nodes;
    const detail::CycleIndex& ci = at.ci;
    const long limit = static_cast<long>(nodes.size());
    long n = 0;
    if (at.alive(0)) return n;
    bool back = at.afterT(0);
    const auto& chainNodes = back ? ci.beforeChain : ci.afterChain;
    if (back ? ci.beforeMonotone : ci.afterMonotone) {
        auto it = std::partition_point(chainNodes.begin(), chainNodes.end(), [&](std::uint32_t i) {
            return back ? at.afterT(i) : !at.afterT(i) && !at.alive(i);
        });
        if (it == chainNodes.end() || !at.alive(*it)) return -1;
        return *it;
    }
    for (long steps = 0;; ++steps) {
        if (steps > limit || n < 0) return -1;
        if (at.alive(n)) return n;
        n = ci.find(at.afterT(n) ? nodes[n].before : nodes[n].after);
    }
}

// 6.10.2: the orbit of n under next_t (next, then after links until alive). False when it
// does not return to n within the node count.
bool orbitFrom(const AnimatedCycle& cycle, const NodesAt& at, long n, std::vector<long>& orbit) {
    const auto& nodes = cycle.nodes;
    const long limit = static_cast<long>(nodes.size());
    auto nextAt = [&](long i) -> long {
        long m = at.ci.find(nodes[i].next);
        for (long steps = 0; m >= 0 && !at.alive(m); ++steps) {
            if (steps > limit) return -1;
            m = at.ci.find(nodes[m].after);
        }
        return m;
    };
    orbit.push_back(n);
    for (long m = nextAt(n); m != n; m = nextAt(m)) {
        if (m < 0 || static_cast<long>(orbit.size()) > limit) return false;
        orbit.push_back(m);
    }
    return true;
}

// Gaps at junctions that touch an inbetween edge (6.10.4); where key edges meet, a gap is a
// key edge's end off its vertex, which the key-cell geometry checks report.
double junctionGaps(const detail::WalkScratch& w) {
    double gap = 0.0;
    const auto& ends = w.ends;
    const auto& inbetween = w.inbetween;
    std::size_t m = ends.size();
    for (std::size_t k = 0; k < m; ++k) {
        std::size_t next = (k + 1) % m;
        if (inbetween[k] || inbetween[next]) gap = std::max(gap, distance(ends[k].second, ends[next].first));
    }
    for (const auto& [k, p] : w.vertexAt) {
        if (m == 0) break;
        std::size_t before = (k + m - 1) % m, after = k % m;
        if (inbetween[before]) gap = std::max(gap, distance(p, ends[before].second));
        if (inbetween[after]) gap = std::max(gap, distance(p, ends[after].first));
    }
    return gap;
}

}  // namespace

bool EvalEngine::walkIndexed(const AnimatedCycle& cycle, const detail::CycleIndex& ci, double t, FaceCycle& out,
                             detail::WalkScratch& scratch, EvalError* error, Walk mode) const {
    out.kind = CycleKind::NonSimple;  // as FaceCycle{}, keeping the storage
    out.halfedges.clear();
    out.vertex = 0;
    out.points.clear();
    out.maxGap = 0.0;
    scratch.orbit.clear();
    scratch.ends.clear();
    scratch.inbetween.clear();
    scratch.vertexAt.clear();
    if (cycle.nodes.empty()) return fail(error, EvalError::EmptyCycle);
    if (!ci.resolved) return fail(error, EvalError::BadReference);
    const NodesAt at{ci, t};
    long n = startNode(cycle, at);
    if (n < 0) return fail(error, EvalError::NoNodeAtTime);
    if (!orbitFrom(cycle, at, n, scratch.orbit)) return fail(error, EvalError::OpenOrbit);
    auto& orbit = scratch.orbit;
    const auto& view = ci.view;
    if (std::all_of(orbit.begin(), orbit.end(), [&](long i) { return view[i].isVertex; }))
        return steinerAt(ci, t, orbit, out, error, mode != Walk::Cells);
    // Start at an edge node (6.10.3) so the polyline begins at a junction.
    auto firstEdge = std::find_if(orbit.begin(), orbit.end(), [&](long i) { return !view[i].isVertex; });
    std::rotate(orbit.begin(), firstEdge, orbit.end());
    if (!piecesAt(cycle, ci, t, out, scratch, error, mode)) return false;
    out.maxGap = junctionGaps(scratch);
    return true;
}

// A Steiner cycle: one vertex (several vertex nodes in a ring are reported as gaps).
bool EvalEngine::steinerAt(const detail::CycleIndex& ci, double t, const std::vector<long>& orbit, FaceCycle& out,
                           EvalError* error, bool geometry) const {
    const auto& view = ci.view;
    out.kind = CycleKind::Steiner;
    out.vertex = layer_.idOf(view[orbit.front()].cell);
    if (!geometry) return true;
    auto p = vertexPosition(view[orbit.front()].cell, t, error);
    if (!p) return false;
    out.points.push_back(*p);
    for (long i : orbit) {
        auto q = vertexPosition(view[i].cell, t, error);
        if (!q) return false;
        out.maxGap = std::max(out.maxGap, distance(*p, *q));
    }
    return true;
}

// The halfedges of the orbit (from an edge node) and, with geometry, their points and the
// ends of every piece and vertex for junctionGaps(). The junction walk takes only a piece's
// first point where its ends are known exactly without sampling it.
bool EvalEngine::piecesAt(const AnimatedCycle& cycle, const detail::CycleIndex& ci, double t, FaceCycle& out,
                          detail::WalkScratch& scratch, EvalError* error, Walk mode) const {
    const bool geometry = mode != Walk::Cells;
    const auto& view = ci.view;
    bool allClosed = true;
    for (long i : scratch.orbit) {
        if (view[i].isVertex && !geometry) continue;
        if (view[i].isVertex) {
            auto p = vertexPosition(view[i].cell, t, error);
            if (!p) return false;
            scratch.vertexAt.emplace_back(scratch.ends.size(), *p);
            continue;
        }
        CellRef c = view[i].cell;
        bool closed =
            c.kind == CellKind::KeyEdge ? layer_.keyEdges[c.index].closed : layer_.inbetweenEdges[c.index].closed;
        allClosed = allClosed && closed;
        bool forward = cycle.nodes[i].orientation != Orientation::Backward;
        out.halfedges.push_back(Halfedge{layer_.idOf(c), forward});
        if (!geometry) continue;
        Vec2 a, b;
        bool exact = mode == Walk::Junctions && view[i].proven &&
                     (view[i].fixed ? detail::endsAt(view[i].ends, t, a, b) : exactEnds(c, t, a, b));
        if (exact) {
            if (!forward) std::swap(a, b);
            out.points.push_back(a);
        } else {
            if (!edgeCurve(c, t, scratch.curve, error)) return false;
            if (scratch.curve.empty()) continue;
            appendPiece(scratch.curve, forward, out.points, a, b);
        }
        scratch.ends.emplace_back(a, b);
        scratch.inbetween.push_back(c.kind == CellKind::InbetweenEdge);
    }
    out.kind = allClosed ? CycleKind::Simple : CycleKind::NonSimple;
    return true;
}

bool EvalEngine::faceCycles(CellRef face, double t, std::vector<FaceCycle>& out, EvalError* error) const {
    out.clear();
    if (face.kind == CellKind::KeyFace && face.index < layer_.keyFaces.size()) {
        for (const Cycle& c : layer_.keyFaces[face.index].cycles) {
            out.emplace_back();
            if (!keyCycle(c, out.back(), error)) return false;
        }
        return true;
    }
    if (face.kind != CellKind::InbetweenFace || face.index >= layer_.inbetweenFaces.size())
        return fail(error, EvalError::BadReference);
    if (!aliveAt(face, t)) return fail(error, EvalError::NotAlive);
    detail::WalkScratch scratch;  // one call walks all the face's cycles
    for (const AnimatedCycle& c : layer_.inbetweenFaces[face.index].cycles) {
        out.emplace_back();
        if (!animatedCycleAt(c, t, out.back(), scratch, error)) return false;
    }
    return true;
}

}  // namespace vac
