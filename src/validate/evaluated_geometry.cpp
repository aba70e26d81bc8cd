// SPDX-License-Identifier: MIT
// Geometric invariants that need evaluation (spec/evaluation.md 6.14): an inbetween edge's
// interpolated geometry meets its boundary, and the cycles of an inbetween face close, at
// every key time of the boundary and at sampled times between them. Each cell gets one
// report with its worst deviation and the time where it occurs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "eval/cycle_index.hpp"
#include "eval/distance.hpp"
#include "eval/engine.hpp"
#include "validate/context.hpp"

namespace vac::detail {

namespace {

// Sampled times strictly inside each gap between consecutive checkpoints (6.14).
constexpr int kSamplesPerGap = 4;
// Checkpoints beyond this are thinned (evenly) so one cell costs a bounded number of times.
constexpr std::size_t kMaxCheckpoints = 512;

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

// Sorted distinct checkpoints in [t1, t2] plus sampled times inside each gap.
// `keys` is scratch (sorted and thinned in place); the times go to `out`.
void checkTimes(std::vector<double>& keys, double t1, double t2, bool includeEnds, std::vector<double>& out) {
    keys.push_back(t1);
    keys.push_back(t2);
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    keys.erase(std::remove_if(keys.begin(), keys.end(), [&](double t) { return !(t >= t1 && t <= t2); }), keys.end());
    if (keys.size() > kMaxCheckpoints) {
        std::vector<double> thin;
        for (std::size_t k = 0; k < kMaxCheckpoints; ++k)
            thin.push_back(keys[k * (keys.size() - 1) / (kMaxCheckpoints - 1)]);
        keys.swap(thin);
    }
    out.clear();
    for (std::size_t k = 0; k < keys.size(); ++k) {
        bool end = keys[k] == t1 || keys[k] == t2;
        if (!end || includeEnds) out.push_back(keys[k]);
        if (k + 1 < keys.size())
            for (int j = 1; j <= kSamplesPerGap; ++j)
                out.push_back(keys[k] + (keys[k + 1] - keys[k]) * j / (kSamplesPerGap + 1));
    }
}

// The worst deviation of one cell. Points agree when |p - q| <= tolerance * max(1, |q.x|,
// |q.y|) for the reference point q (spec 11.7); the worst is the largest excess over that.
struct Worst {
    explicit Worst(double tol) : tolerance(tol) {}
    double tolerance = 0.0;
    double ratio = 0.0;  // deviation / allowed, of the worst so far
    double deviation = 0.0;
    double time = 0.0;
    std::string where;
    bool failed() const { return ratio > 1.0; }
    void add(double d, Vec2 ref, double t, const char* w) {
        if (std::isnan(d)) d = INFINITY;
        double allowed = tolerance * std::max({1.0, std::fabs(ref.x), std::fabs(ref.y)});
        double r = d == 0.0 ? 0.0 : allowed > 0.0 ? d / allowed : INFINITY;
        if (r > ratio) {
            ratio = r;
            deviation = d;
            time = t;
            where = w;
        }
    }
};

// The key vertex an inbetween vertex starts or ends at (null when unresolved).
const KeyVertex* keyEnd(const Layer& l, const IdIndex& index, Id iv, bool after) {
    auto r = index.find(iv);
    if (!r || r->kind != CellKind::InbetweenVertex) return nullptr;
    const InbetweenVertex& v = l.inbetweenVertices[r->index];
    auto k = index.find(after ? v.after : v.before);
    if (!k || k->kind != CellKind::KeyVertex) return nullptr;
    return &l.keyVertices[k->index];
}

// Jumps of an animated vertex at its intermediate key times, and those times.
void animatedVertexJumps(const Layer& l, const IdIndex& index, const AnimatedVertex& av, Worst& w,
                         std::vector<double>& times) {
    for (std::size_t j = 0; j + 1 < av.vertices.size(); ++j) {
        const KeyVertex* a = keyEnd(l, index, av.vertices[j], true);
        const KeyVertex* b = keyEnd(l, index, av.vertices[j + 1], false);
        if (!a || !b) continue;
        times.push_back(a->time);
        w.add(distance(a->position, b->position), a->position, a->time, "the animated vertex jumps");
    }
}

bool finiteCurve(const std::vector<Sample>& c) {
    for (const Sample& s : c)
        if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.width)) return false;
    return true;
}

// Cascade suppression: a cell that is broken, or references a broken cell directly, is not
// evaluated (a direct scan: boundary() would cost O(n) per cell).
bool brokenAround(const LayerContext& ctx, CellRef r) {
    if (ctx.broken(r)) return true;
    auto bad = [&](Id id) {
        auto c = ctx.index.find(id);
        return c && ctx.broken(*c);
    };
    auto chain = [&](const std::vector<Halfedge>& hs, Id v) {
        if (hs.empty()) return bad(v);
        for (const Halfedge& h : hs)
            if (bad(h.edge)) return true;
        return false;
    };
    auto animated = [&](const AnimatedVertex& av) {
        for (Id v : av.vertices)
            if (bad(v)) return true;
        return false;
    };
    if (r.kind == CellKind::InbetweenEdge) {
        const InbetweenEdge& e = ctx.layer.inbetweenEdges[r.index];
        if (e.closed)
            return chain(e.beforeCycle.halfedges, e.beforeCycle.vertex) ||
                   chain(e.afterCycle.halfedges, e.afterCycle.vertex);
        return chain(e.beforePath.halfedges, e.beforePath.vertex) || chain(e.afterPath.halfedges, e.afterPath.vertex) ||
               animated(e.start) || animated(e.end);
    }
    if (r.kind == CellKind::InbetweenFace)
        for (const AnimatedCycle& c : ctx.layer.inbetweenFaces[r.index].cycles)
            for (const AnimatedCycleNode& n : c.nodes)
                if (bad(n.cell)) return true;
    return false;
}

// Position of the vertex a path starts (end = false) or ends at.
std::optional<Vec2> pathVertex(const LayerContext& ctx, const Path& p, bool end) {
    Id v = p.vertex;
    if (!p.isVertex()) {
        const Halfedge& h = end ? p.halfedges.back() : p.halfedges.front();
        auto e = ctx.lookup(h.edge, {CellKind::KeyEdge});
        if (!e) return std::nullopt;
        const KeyEdge& k = ctx.layer.keyEdges[e->index];
        v = (h.forward != end) ? k.start : k.end;
    }
    auto k = ctx.lookup(v, {CellKind::KeyVertex});
    if (!k) return std::nullopt;
    return ctx.layer.keyVertices[k->index].position;
}

// An open edge's ends at t1 or t2 against the ends of its before or after path.
void checkPathEnds(const LayerContext& ctx, const InbetweenEdge& e, double t, bool atStart, Vec2 a, Vec2 b, Worst& w) {
    const Path& p = atStart ? e.beforePath : e.afterPath;
    auto ps = pathVertex(ctx, p, false), pe = pathVertex(ctx, p, true);
    if (ps) w.add(distance(a, *ps), *ps, t, "the edge's start is off its path's start vertex");
    if (pe) w.add(distance(b, *pe), *pe, t, "the edge's end is off its path's end vertex");
}

// Every checkpoint sampled: for edges whose finiteness cannot be proven (or evaluation fails).
void sampleInbetweenEdge(const LayerContext& ctx, const EvalEngine& ev, CellRef r, TimeSpan span,
                         const std::vector<double>& keys, Worst& w) {
    const InbetweenEdge& e = ctx.layer.inbetweenEdges[r.index];
    std::vector<Sample> curve;
    std::vector<double> checkpoints = keys, times;
    checkTimes(checkpoints, span.first, span.last, true, times);
    for (double t : times) {
        if (!ev.edgeCurve(r, t, curve)) {  // unevaluable: the reference checks report it
            w = Worst(w.tolerance);
            return;
        }
        if (!finiteCurve(curve)) {
            w.add(INFINITY, Vec2{}, t, "the interpolated curve is not finite");
            return;
        }
        if (e.closed || curve.empty()) continue;
        // Phi(0, t) and Phi(1, t) are the animated vertices at t (6.8.3); at t1 and t2 those
        // are the ends of the before and after paths.
        Vec2 a{curve.front().x, curve.front().y}, b{curve.back().x, curve.back().y};
        auto vs = ev.animatedVertexAt(e.start, t), ve = ev.animatedVertexAt(e.end, t);
        if (vs) w.add(distance(a, vs->position), vs->position, t, "the edge's start is off its start animated vertex");
        if (ve) w.add(distance(b, ve->position), ve->position, t, "the edge's end is off its end animated vertex");
        if (t == span.first || t == span.last) checkPathEnds(ctx, e, t, t == span.first, a, b, w);
    }
}

void checkInbetweenEdge(LayerContext& ctx, const EvalEngine& ev, CellRef r) {
    const InbetweenEdge& e = ctx.layer.inbetweenEdges[r.index];
    auto span = ev.span(r);
    if (!span || !(span->first < span->last)) return;  // the time checks report it
    Worst w(ctx.options.tolerance);
    bool finite = ev.provenFinite(r);
    std::vector<double> keys;
    if (!e.closed) {
        animatedVertexJumps(ctx.layer, ctx.index, e.start, w, keys);
        animatedVertexJumps(ctx.layer, ctx.index, e.end, w, keys);
    }
    if (!finite) {
        sampleInbetweenEdge(ctx, ev, r, *span, keys, w);
    } else if (!e.closed) {
        // Proven evaluable and finite at every t: Phi(0, t) and Phi(1, t) are then exactly the
        // animated vertices (6.8.3), so only t1 and t2, against the paths, can deviate. Same
        // result as sampling every checkpoint, without sampling a curve.
        for (double t : {span->first, span->last}) {
            auto vs = ev.animatedVertexAt(e.start, t), ve = ev.animatedVertexAt(e.end, t);
            if (vs && ve) checkPathEnds(ctx, e, t, t == span->first, vs->position, ve->position, w);
        }
    }
    if (w.failed())
        ctx.report(Code::InbetweenBoundaryDeviation, r,
                   w.where + ": worst deviation " + number(w.deviation) + " at t=" + number(w.time), {}, w.time);
}

// Key times of the cells an inbetween face's animated cycles run through.
void nodeKeyTimes(const LayerContext& ctx, const InbetweenFace& f, std::vector<double>& t) {
    t.clear();
    for (const AnimatedCycle& c : f.cycles)
        for (const AnimatedCycleNode& n : c.nodes) {
            auto r = ctx.index.find(n.cell);
            if (!r) continue;
            if (r->kind == CellKind::KeyVertex) t.push_back(ctx.layer.keyVertices[r->index].time);
            else if (r->kind == CellKind::KeyEdge) t.push_back(ctx.layer.keyEdges[r->index].time);
        }
}

// Storage reused by every face of a range: its cycles prepared once for all its checkpoints.
struct FaceScratch {
    std::vector<detail::CycleIndex> cycles;
    detail::WalkScratch walk;
    FaceCycle cycle;
    std::vector<double> keys, times;
};

void checkInbetweenFace(LayerContext& ctx, const EvalEngine& ev, CellRef r, FaceScratch& scratch) {
    const InbetweenFace& f = ctx.layer.inbetweenFaces[r.index];
    auto span = ev.span(r);
    if (!span || !(span->first < span->last)) return;
    Worst w(ctx.options.tolerance);
    if (scratch.cycles.size() < f.cycles.size()) scratch.cycles.resize(f.cycles.size());
    for (std::size_t k = 0; k < f.cycles.size(); ++k) ev.prepareCycle(f.cycles[k], scratch.cycles[k]);
    FaceCycle& c = scratch.cycle;
    // Every checkpoint is walked, also for faces the topological rules accepted: the walk is
    // the safety net for orbits those rules do not see (fuzz: a face accepted by them whose
    // next links do not close between key times, fuzz/regressions/vec/).
    nodeKeyTimes(ctx, f, scratch.keys);
    checkTimes(scratch.keys, span->first, span->last, false, scratch.times);
    for (double t : scratch.times) {
        for (std::size_t k = 0; k < f.cycles.size(); ++k) {
            EvalError err = EvalError::None;
            if (!ev.animatedCycleJunctions(f.cycles[k], scratch.cycles[k], t, c, scratch.walk, &err)) {
                // Unresolved cells and bad times are the reference and time checks' to report.
                if (err == EvalError::BadReference || err == EvalError::BadTime) return;
                ctx.report(Code::FaceCycleUndefined, r,
                           "animated cycle " + std::to_string(k) + " at t=" + number(t) + ": " + evalErrorMessage(err),
                           {}, t);
                return;
            }
            bool finite = true;
            Vec2 ref{};
            for (const Vec2& p : c.points) {
                finite = finite && std::isfinite(p.x) && std::isfinite(p.y);
                if (std::fabs(p.x) + std::fabs(p.y) > std::fabs(ref.x) + std::fabs(ref.y)) ref = p;
            }
            if (!finite) w.add(INFINITY, Vec2{}, t, "a cycle is not finite");
            else w.add(c.maxGap, ref, t, "a cycle does not close");
        }
    }
    if (w.failed())
        ctx.report(Code::FaceCycleGap, r, w.where + ": worst gap " + number(w.deviation) + " at t=" + number(w.time),
                   {}, w.time);
}

// 6.14.1: an inbetween vertex or edge whose evaluation bound is not below 2^1000 can overflow
// (finite inputs, non-finite results: huge positions over a tiny time span, tangents that
// overflow). It is reported instead of the deviation rules, and marked broken so that the
// cells built on it (edges through its animated vertices, faces through its nodes) are not
// evaluated in turn. Below the limit every number of 6.6-6.10 is finite.
void checkEvaluationRange(LayerContext& ctx, const EvalEngine& ev, CellRef r) {
    if (brokenAround(ctx, r)) return;
    std::optional<double> bound = r.kind == CellKind::InbetweenVertex ? ev.vertexBound(r) : ev.edgeBound(r);
    if (!bound || *bound < kEvaluationLimit) return;  // unevaluable: the reference and time rules say why
    ctx.report(Code::EvaluationOverflow, r,
               "the evaluation bound " + num(*bound) +
                   " is not below 2^1000: evaluating the cell can give a "
                   "number that is not finite");
    ctx.markBroken(r);
}

}  // namespace

std::unique_ptr<EvalEngine> evaluatedTierEvaluator(const LayerContext& ctx) {
    if (!ctx.options.geometry || !ctx.options.evaluated ||
        (ctx.layer.inbetweenVertices.empty() && ctx.layer.inbetweenEdges.empty() && ctx.layer.inbetweenFaces.empty()))
        return nullptr;
    EngineOptions options;
    options.timeIndex = false;  // one pass over the cells: no query by time
    options.cellCache = false;  // each cell is asked about once; faces prepare their cycles
    // The curves' magnitudes, read with the layer's state, are not read again.
    return std::make_unique<EvalEngine>(ctx.layer, ctx.index, options, &ctx.keyEdgeMagnitude);
}

void checkEvaluatedGeometry(LayerContext& ctx, const EvalEngine* evaluator) {
    std::unique_ptr<EvalEngine> own;
    if (!evaluator) {
        own = evaluatedTierEvaluator(ctx);
        evaluator = own.get();
    }
    if (!evaluator) return;
    const EvalEngine& ev = *evaluator;
    // Every edge of the layer is proven finite at once when the layer's largest magnitudes
    // are small enough (EvalEngine::layerEdgeBound() bounds every edgeBound()).
    const bool allProven = ev.layerEdgeBound() < kSafeMagnitude;
    // The range rule first, so that its cells are broken before any cell built on them is
    // checked: the inbetween vertices, then the inbetween edges, which read the vertices'
    // flags (each step marks only the cells it checks). layerEdgeBound() bounds every
    // vertexBound() and edgeBound(): below the limit it proves the whole layer at once.
    if (!(ev.layerEdgeBound() < kEvaluationLimit)) {
        auto range = [&ev](CellKind kind) {
            return [&ev, kind](LayerContext& c, std::uint32_t begin, std::uint32_t end) {
                for (std::uint32_t i = begin; i < end; ++i) checkEvaluationRange(c, ev, CellRef{kind, i});
            };
        };
        runRules(ctx, {{ctx.layer.inbetweenVertices.size(), range(CellKind::InbetweenVertex)}});
        runRules(ctx, {{ctx.layer.inbetweenEdges.size(), range(CellKind::InbetweenEdge)}});
    }
    // The deviations, in depth order; they mark nothing.
    const bool topologyChecked = ctx.topologyChecked;
    auto deviations = [&ev, allProven, topologyChecked](LayerContext& c, std::uint32_t begin, std::uint32_t end) {
        FaceScratch scratch;
        for (std::uint32_t k = begin; k < end; ++k) {
            CellRef r = c.layer.order[k];
            if (!c.layer.contains(r)) continue;
            // An edge the topological rules accepted has chained animated vertices that start and
            // end at its paths' vertices (3.1, 11.4): its jumps and its deviations at t1 and t2 are
            // distances from a key vertex to itself. Proven finite, nothing is left to see. Such
            // an edge's references resolve and its times increase, so its edgeBound() exists and
            // is at most layerEdgeBound(); a broken edge is skipped by brokenAround() either way.
            if (r.kind == CellKind::InbetweenEdge && topologyChecked && (allProven || ev.provenFinite(r))) continue;
            if (brokenAround(c, r)) continue;
            if (r.kind == CellKind::InbetweenEdge) checkInbetweenEdge(c, ev, r);
            else if (r.kind == CellKind::InbetweenFace) checkInbetweenFace(c, ev, r, scratch);
        }
    };
    runRules(ctx, {{ctx.layer.order.size(), deviations}});
}

}  // namespace vac::detail
