// SPDX-License-Identifier: MIT
// Topology and time of every cell except inbetween faces (spec 3.1, 3.5-3.7, 4.1, 4.2):
// key edges at their vertices' time, key-face cycles at the face's time, paths and cycles
// chained, animated vertices chained and joining the path ends, t1 < t2.
// Cells are checked in boundary order (vertices, edges, faces), so a cell whose boundary
// is already broken is skipped instead of being blamed for the same cause; it is marked
// broken in turn (silently), so that suppression reaches every cell built on it.
#include <string>

#include "validate/chains.hpp"

namespace vac::detail {

namespace {

void keyEdges(LayerContext& ctx, std::uint32_t begin, std::uint32_t end) {
    const Layer& l = ctx.layer;
    for (std::uint32_t i = begin; i < end; ++i) {
        CellRef c{CellKind::KeyEdge, i};
        const KeyEdge& e = l.keyEdges[i];
        if (e.closed || ctx.broken(c)) continue;
        for (Id vid : {e.start, e.end}) {
            auto v = ctx.lookup(vid, {CellKind::KeyVertex});
            if (!v || ctx.broken(*v)) {
                ctx.markBroken(c);
                break;
            }
            double tv = l.keyVertices[v->index].time;
            if (tv == e.time) continue;
            ctx.report(Code::EdgeVertexTime, c,
                       std::string(vid == e.start ? "start" : "end") + " vertex " + std::to_string(vid) +
                           " is at time " + num(tv) + ", the edge at time " + num(e.time),
                       {vid}, e.time);
            ctx.markBroken(c);
            if (e.start == e.end) break;
        }
    }
}

void keyFaces(LayerContext& ctx, std::uint32_t begin, std::uint32_t end) {
    const Layer& l = ctx.layer;
    for (std::uint32_t i = begin; i < end; ++i) {
        CellRef c{CellKind::KeyFace, i};
        const KeyFace& f = l.keyFaces[i];
        if (ctx.broken(c)) continue;
        // Every cycle is checked, so that repeated problems fold into one counted diagnostic.
        for (std::size_t k = 0; k < f.cycles.size(); ++k) {
            const Cycle& cy = f.cycles[k];
            std::string what = "cycle " + std::to_string(k);
            auto info = checkChain(ctx, c, cy.halfedges, cy.vertex, true, what.c_str());
            if (!info || info->time == f.time) continue;
            Id first = cy.isVertex() ? cy.vertex : cy.halfedges.front().edge;
            ctx.report(Code::FaceCycleTime, c,
                       what + " is at time " + num(info->time) + ", the face at time " + num(f.time), {first}, f.time);
            ctx.markBroken(c);
        }
    }
}

void inbetweenVertices(LayerContext& ctx, std::uint32_t begin, std::uint32_t end) {
    const Layer& l = ctx.layer;
    for (std::uint32_t i = begin; i < end; ++i) {
        CellRef c{CellKind::InbetweenVertex, i};
        const InbetweenVertex& v = l.inbetweenVertices[i];
        if (ctx.broken(c)) continue;
        auto b = ctx.lookup(v.before, {CellKind::KeyVertex});
        auto a = ctx.lookup(v.after, {CellKind::KeyVertex});
        if (!a || !b || ctx.broken(*a) || ctx.broken(*b)) {
            ctx.markBroken(c);
            continue;
        }
        double t1 = l.keyVertices[b->index].time, t2 = l.keyVertices[a->index].time;
        if (t1 < t2) continue;
        ctx.report(Code::TimeOrder, c,
                   "before vertex " + std::to_string(v.before) + " is at time " + num(t1) +
                       ", not earlier than after vertex " + std::to_string(v.after) + " at time " + num(t2),
                   {v.before, v.after}, t1);
        ctx.markBroken(c);
    }
}

// The before and after key vertices of an animated vertex, after checking it is non-empty and
// chained. Empty when it is not (reported) or when one of its inbetween vertices is broken.
struct AnimatedEnds {
    Id before = 0;
    Id after = 0;
};
std::optional<AnimatedEnds> animatedVertex(LayerContext& ctx, CellRef c, const AnimatedVertex& av, const char* what) {
    const Layer& l = ctx.layer;
    if (av.vertices.empty()) {
        ctx.report(Code::EmptyAnimatedVertex, c, std::string("the ") + what + " animated vertex is empty");
        ctx.markBroken(c);
        return std::nullopt;
    }
    const InbetweenVertex* prev = nullptr;
    AnimatedEnds ends;
    bool ok = true;
    for (Id id : av.vertices) {
        auto r = ctx.lookup(id, {CellKind::InbetweenVertex});
        if (!r || ctx.broken(*r)) {
            ctx.markBroken(c);  // silently: a broken boundary is blamed once, where it is
            return std::nullopt;
        }
        const InbetweenVertex& v = l.inbetweenVertices[r->index];
        if (!prev) ends.before = v.before;
        if (prev && prev->after != v.before) {
            ctx.report(Code::AnimatedVertexNotChained, c,
                       std::string("the ") + what + " animated vertex: inbetween vertex " + std::to_string(prev->id) +
                           " ends at key vertex " + std::to_string(prev->after) + " but the next one, " +
                           std::to_string(id) + ", starts at key vertex " + std::to_string(v.before),
                       {prev->id, id});
            ok = false;
        }
        prev = &v;
    }
    if (!ok) {
        ctx.markBroken(c);
        return std::nullopt;
    }
    ends.after = prev->after;
    return ends;
}

void openInbetweenEdge(LayerContext& ctx, CellRef c, const InbetweenEdge& e) {
    auto before = checkChain(ctx, c, e.beforePath.halfedges, e.beforePath.vertex, false, "the before");
    auto after = checkChain(ctx, c, e.afterPath.halfedges, e.afterPath.vertex, false, "the after");
    auto start = animatedVertex(ctx, c, e.start, "start");
    auto end = animatedVertex(ctx, c, e.end, "end");
    if (!before || !after) return;
    if (before->time >= after->time) {
        ctx.report(Code::TimeOrder, c,
                   "the before path is at time " + num(before->time) + ", not earlier than the after path at time " +
                       num(after->time),
                   {}, before->time);
        ctx.markBroken(c);
        return;
    }
    // The paper's four equations (spec 3.1, inbetween open edge).
    auto agree = [&](const std::optional<AnimatedEnds>& av, const char* which, Id pathBefore, Id pathAfter) {
        if (!av) return;
        if (av->before != pathBefore) {
            ctx.report(Code::AnimatedVertexMismatch, c,
                       std::string("the ") + which + " animated vertex starts at key vertex " +
                           std::to_string(av->before) + ", but the before path's " + which + " vertex is " +
                           std::to_string(pathBefore),
                       {av->before, pathBefore}, before->time);
            ctx.markBroken(c);
        }
        if (av->after != pathAfter) {
            ctx.report(Code::AnimatedVertexMismatch, c,
                       std::string("the ") + which + " animated vertex ends at key vertex " +
                           std::to_string(av->after) + ", but the after path's " + which + " vertex is " +
                           std::to_string(pathAfter),
                       {av->after, pathAfter}, after->time);
            ctx.markBroken(c);
        }
    };
    agree(start, "start", before->start, after->start);
    agree(end, "end", before->end, after->end);
}

void closedInbetweenEdge(LayerContext& ctx, CellRef c, const InbetweenEdge& e) {
    auto before = checkChain(ctx, c, e.beforeCycle.halfedges, e.beforeCycle.vertex, true, "the before");
    auto after = checkChain(ctx, c, e.afterCycle.halfedges, e.afterCycle.vertex, true, "the after");
    if (!before || !after || before->time < after->time) return;
    ctx.report(Code::TimeOrder, c,
               "the before cycle is at time " + num(before->time) + ", not earlier than the after cycle at time " +
                   num(after->time),
               {}, before->time);
    ctx.markBroken(c);
}

void inbetweenEdges(LayerContext& ctx, std::uint32_t begin, std::uint32_t end) {
    const Layer& l = ctx.layer;
    for (std::uint32_t i = begin; i < end; ++i) {
        CellRef c{CellKind::InbetweenEdge, i};
        if (ctx.broken(c)) continue;
        const InbetweenEdge& e = l.inbetweenEdges[i];
        if (e.closed) closedInbetweenEdge(ctx, c, e);
        else openInbetweenEdge(ctx, c, e);
    }
}

}  // namespace

// Each step reads the broken flags of the cells the steps before it checked: key edges read
// key vertices (structure), key faces key edges, inbetween vertices key vertices, inbetween
// edges all three.
void checkCells(LayerContext& ctx) {
    const Layer& l = ctx.layer;
    runRules(ctx, {{l.keyEdges.size(), keyEdges}});
    runRules(ctx, {{l.keyFaces.size(), keyFaces}, {l.inbetweenVertices.size(), inbetweenVertices}});
    runRules(ctx, {{l.inbetweenEdges.size(), inbetweenEdges}});
}

}  // namespace vac::detail
