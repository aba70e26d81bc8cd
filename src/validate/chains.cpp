// SPDX-License-Identifier: MIT
#include "validate/chains.hpp"

#include <string>

namespace vac::detail {

namespace {
std::string halfedgeName(const Halfedge& h) { return std::to_string(h.edge) + (h.forward ? "+" : "-"); }
}  // namespace

std::optional<ChainInfo> checkChain(LayerContext& ctx, CellRef owner, const std::vector<Halfedge>& hs, Id vertex,
                                    bool cycle, const char* what) {
    const Layer& l = ctx.layer;
    if (hs.empty()) {
        auto v = ctx.lookup(vertex, {CellKind::KeyVertex});
        if (!v || ctx.broken(*v)) {
            ctx.markBroken(owner);  // silently: the owner's dependents are suppressed too
            return std::nullopt;
        }
        return ChainInfo{vertex, vertex, l.keyVertices[v->index].time};
    }
    // Resolve first: a chain through a broken edge is that edge's problem, not the owner's.
    // One lookup per halfedge, into scratch space reused by every chain of the layer.
    std::vector<const KeyEdge*>& edges = ctx.chainEdges;
    edges.clear();
    for (const Halfedge& h : hs) {
        auto e = ctx.lookup(h.edge, {CellKind::KeyEdge});
        if (!e || ctx.broken(*e)) {
            ctx.markBroken(owner);
            return std::nullopt;
        }
        edges.push_back(&l.keyEdges[e->index]);
    }
    auto edge = [&](const Halfedge& h) -> const KeyEdge& { return *edges[static_cast<std::size_t>(&h - hs.data())]; };
    const KeyEdge& first = edge(hs.front());
    ChainInfo info{0, 0, first.time};
    if (!cycle) {
        for (const Halfedge& h : hs)
            if (edge(h).closed) {
                ctx.report(Code::PathClosedEdge, owner,
                           std::string(what) + " path contains the closed halfedge " + halfedgeName(h), {h.edge});
                ctx.markBroken(owner);
                return std::nullopt;
            }
    } else if (first.closed) {
        for (const Halfedge& h : hs)
            if (h.edge != hs.front().edge || h.forward != hs.front().forward) {
                ctx.report(Code::CycleMixedHalfedges, owner,
                           std::string(what) + " cycle starts with the closed halfedge " + halfedgeName(hs.front()) +
                               " but also holds " + halfedgeName(h) + "; a closed halfedge can only be repeated",
                           {h.edge});
                ctx.markBroken(owner);
                return std::nullopt;
            }
        return info;
    } else {
        for (const Halfedge& h : hs)
            if (edge(h).closed) {
                ctx.report(
                    Code::CycleMixedHalfedges, owner,
                    std::string(what) + " cycle of open halfedges also holds the closed halfedge " + halfedgeName(h),
                    {h.edge});
                ctx.markBroken(owner);
                return std::nullopt;
            }
    }
    bool ok = true;
    std::size_t n = hs.size();
    std::size_t junctions = cycle ? n : n - 1;
    for (std::size_t j = 0; j < junctions; ++j) {
        const Halfedge& a = hs[j];
        const Halfedge& b = hs[(j + 1) % n];
        Id end = halfedgeEnd(edge(a), a.forward);
        Id start = halfedgeStart(edge(b), b.forward);
        if (end == start) continue;
        ctx.report(cycle ? Code::CycleNotChained : Code::PathNotChained, owner,
                   std::string(what) + (cycle ? " cycle" : " path") + ": halfedge " + halfedgeName(a) +
                       " ends at vertex " + std::to_string(end) + " but the next halfedge " + halfedgeName(b) +
                       " starts at vertex " + std::to_string(start),
                   {a.edge, b.edge});
        ok = false;
    }
    if (!ok) {
        ctx.markBroken(owner);
        return std::nullopt;
    }
    info.start = halfedgeStart(first, hs.front().forward);
    info.end = halfedgeEnd(edge(hs.back()), hs.back().forward);
    return info;
}

bool chainContains(const LayerContext& ctx, const std::vector<Halfedge>& hs, Id vertex, Id cell) {
    if (hs.empty()) return vertex == cell;
    for (const Halfedge& h : hs) {
        if (h.edge == cell) return true;
        auto e = ctx.lookup(h.edge, {CellKind::KeyEdge});
        if (!e) continue;
        const KeyEdge& k = ctx.layer.keyEdges[e->index];
        if (!k.closed && (k.start == cell || k.end == cell)) return true;
    }
    return false;
}

}  // namespace vac::detail
