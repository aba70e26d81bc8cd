// Geometric invariants that need evaluation (spec/evaluation.md 6.14): an inbetween edge's
// interpolated geometry meets its boundary, and the cycles of an inbetween face close, at
// every key time of the boundary and at sampled times between them. Each cell gets one
// report with its worst deviation and the time where it occurs.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "validate/context.hpp"
#include "vac/eval.hpp"

namespace vac::detail {

namespace {

// Sampled times strictly inside each gap between consecutive checkpoints (6.14).
constexpr int kSamplesPerGap = 4;
// Checkpoints beyond this are thinned (evenly) so one cell costs a bounded number of times.
constexpr std::size_t kMaxCheckpoints = 512;

double dist(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

std::string number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

// Sorted distinct checkpoints in [t1, t2] plus sampled times inside each gap.
std::vector<double> checkTimes(std::vector<double> keys, double t1, double t2, bool includeEnds) {
    keys.push_back(t1);
    keys.push_back(t2);
    std::sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    keys.erase(std::remove_if(keys.begin(), keys.end(), [&](double t) { return !(t >= t1 && t <= t2); }), keys.end());
    if (keys.size() > kMaxCheckpoints) {
        std::vector<double> thin;
        for (std::size_t k = 0; k < kMaxCheckpoints; ++k) thin.push_back(keys[k * (keys.size() - 1) / (kMaxCheckpoints - 1)]);
        keys.swap(thin);
    }
    std::vector<double> out;
    for (std::size_t k = 0; k < keys.size(); ++k) {
        bool end = keys[k] == t1 || keys[k] == t2;
        if (!end || includeEnds) out.push_back(keys[k]);
        if (k + 1 < keys.size())
            for (int j = 1; j <= kSamplesPerGap; ++j)
                out.push_back(keys[k] + (keys[k + 1] - keys[k]) * j / (kSamplesPerGap + 1));
    }
    return out;
}

struct Worst {
    double deviation = 0.0;
    double time = 0.0;
    std::string where;
    void add(double d, double t, const char* w) {
        if (std::isnan(d)) d = INFINITY;
        if (d > deviation) {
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
        w.add(dist(a->position, b->position), a->time, "the animated vertex jumps");
    }
}

bool finiteCurve(const std::vector<Sample>& c) {
    for (const Sample& s : c)
        if (!std::isfinite(s.x) || !std::isfinite(s.y) || !std::isfinite(s.width)) return false;
    return true;
}

void checkInbetweenEdge(LayerContext& ctx, const Evaluator& ev, CellRef r) {
    const InbetweenEdge& e = ctx.layer.inbetweenEdges[r.index];
    auto span = ev.span(r);
    if (!span || !(span->first < span->last)) return;  // the time checks report it
    Worst w;
    std::vector<double> keys;
    std::vector<Sample> curve;
    if (e.closed) {
        // The ends of the interpolation are the cycles' curves: they must close (6.3).
        FaceCycle c;
        if (ev.keyCycle(e.beforeCycle, c)) w.add(c.maxGap, span->first, "the before cycle does not close");
        if (ev.keyCycle(e.afterCycle, c)) w.add(c.maxGap, span->last, "the after cycle does not close");
    } else {
        animatedVertexJumps(ctx.layer, ctx.index, e.start, w, keys);
        animatedVertexJumps(ctx.layer, ctx.index, e.end, w, keys);
    }
    for (double t : checkTimes(keys, span->first, span->last, true)) {
        EvalError err = EvalError::None;
        if (!ev.edgeCurve(r, t, curve, &err)) return;  // unevaluable: the reference checks report it
        if (!finiteCurve(curve)) {
            w.add(INFINITY, t, "the interpolated curve is not finite");
            break;
        }
        if (e.closed || (t != span->first && t != span->last) || curve.empty()) continue;
        // At t1 and t2 the warped interpolation must be the path's own curve: the warp there
        // moves the path's ends onto the animated vertices (6.8.3).
        {
            const Path& p = t == span->first ? e.beforePath : e.afterPath;
            if (p.isVertex()) {
                auto k = ctx.lookup(p.vertex, {CellKind::KeyVertex});
                if (!k) continue;
                Vec2 v = ctx.layer.keyVertices[k->index].position;
                w.add(std::max(dist(v, Vec2{curve.front().x, curve.front().y}),
                               dist(v, Vec2{curve.back().x, curve.back().y})),
                      t, "the path's vertex is not where its animated vertices are");
                continue;
            }
            auto first = ctx.lookup(p.halfedges.front().edge, {CellKind::KeyEdge});
            auto last = ctx.lookup(p.halfedges.back().edge, {CellKind::KeyEdge});
            if (!first || !last) continue;
            const KeyEdge& ef = ctx.layer.keyEdges[first->index];
            const KeyEdge& el = ctx.layer.keyEdges[last->index];
            if (ef.curve.empty() || el.curve.empty()) continue;
            const Sample& a = p.halfedges.front().forward ? ef.curve.front() : ef.curve.back();
            const Sample& b = p.halfedges.back().forward ? el.curve.back() : el.curve.front();
            w.add(std::max(dist(Vec2{a.x, a.y}, Vec2{curve.front().x, curve.front().y}),
                           dist(Vec2{b.x, b.y}, Vec2{curve.back().x, curve.back().y})),
                  t, "the path's curve does not end where its animated vertices are");
        }
    }
    if (w.deviation > ctx.options.tolerance)
        ctx.report(Code::InbetweenBoundaryDeviation, r,
                   w.where + ": worst deviation " + number(w.deviation) + " at t=" + number(w.time), {}, w.time);
}

// Key times of the cells an inbetween face's animated cycles run through.
std::vector<double> nodeKeyTimes(const LayerContext& ctx, const InbetweenFace& f) {
    std::vector<double> t;
    for (const AnimatedCycle& c : f.cycles)
        for (const AnimatedCycleNode& n : c.nodes) {
            auto r = ctx.index.find(n.cell);
            if (!r) continue;
            if (r->kind == CellKind::KeyVertex) t.push_back(ctx.layer.keyVertices[r->index].time);
            else if (r->kind == CellKind::KeyEdge) t.push_back(ctx.layer.keyEdges[r->index].time);
        }
    return t;
}

void checkInbetweenFace(LayerContext& ctx, const Evaluator& ev, CellRef r) {
    const InbetweenFace& f = ctx.layer.inbetweenFaces[r.index];
    auto span = ev.span(r);
    if (!span || !(span->first < span->last)) return;
    Worst w;
    FaceCycle c;
    for (double t : checkTimes(nodeKeyTimes(ctx, f), span->first, span->last, false)) {
        for (std::size_t k = 0; k < f.cycles.size(); ++k) {
            EvalError err = EvalError::None;
            if (!ev.animatedCycleAt(f.cycles[k], t, c, &err)) {
                // Unresolved cells and bad times are the reference and time checks' to report.
                if (err == EvalError::BadReference || err == EvalError::BadTime) return;
                ctx.report(Code::FaceCycleUndefined, r,
                           "animated cycle " + std::to_string(k + 1) + " at t=" + number(t) + ": " + evalErrorName(err),
                           {}, t);
                return;
            }
            w.add(c.maxGap, t, "a cycle does not close");
        }
    }
    if (w.deviation > ctx.options.tolerance)
        ctx.report(Code::FaceCycleGap, r, w.where + ": worst gap " + number(w.deviation) + " at t=" + number(w.time),
                   {}, w.time);
}

}  // namespace

void checkEvaluatedGeometry(LayerContext& ctx) {
    if (!ctx.options.geometry || (ctx.layer.inbetweenEdges.empty() && ctx.layer.inbetweenFaces.empty())) return;
    Evaluator ev(ctx.layer);
    for (CellRef r : ctx.layer.order) {
        if (!ctx.layer.contains(r) || ctx.broken(r)) continue;
        if (r.kind == CellKind::InbetweenEdge) checkInbetweenEdge(ctx, ev, r);
        else if (r.kind == CellKind::InbetweenFace) checkInbetweenFace(ctx, ev, r);
    }
}

}  // namespace vac::detail
