// SPDX-License-Identifier: MIT
// Structural rules (spec 3.2, 3.8, 3.10): depth order, unique ids, references that resolve
// to a cell of an allowed type, animated-cycle node labels, finite numbers and valid strings
// (the last two matter for documents built in code; the readers reject them at the source).
#include <algorithm>
#include <cmath>

#include "util/number.hpp"
#include "validate/context.hpp"
#include "eval/engine.hpp"

namespace vac::detail {

namespace {

constexpr std::initializer_list<CellKind> kVertex = {CellKind::KeyVertex};
constexpr std::initializer_list<CellKind> kEdge = {CellKind::KeyEdge};
constexpr std::initializer_list<CellKind> kFace = {CellKind::KeyFace};
constexpr std::initializer_list<CellKind> kInbetweenVertex = {CellKind::InbetweenVertex};
constexpr std::initializer_list<CellKind> kNodeCell = {CellKind::KeyVertex, CellKind::KeyEdge,
                                                       CellKind::InbetweenVertex, CellKind::InbetweenEdge};

void chainRefs(LayerContext& ctx, CellRef c, const std::vector<Halfedge>& hs, Id vertex, const char* what) {
    if (hs.empty()) {
        ctx.resolve(c, vertex, kVertex, what);
        return;
    }
    for (const Halfedge& h : hs) ctx.resolve(c, h.edge, kEdge, what);
}

void finite(LayerContext& ctx, CellRef c, double v, const char* what) {
    if (!std::isfinite(v)) {
        ctx.report(Code::NonFiniteNumber, c, std::string(what) + " is not a finite number");
        ctx.markBroken(c);
    }
}

void colorRange(LayerContext& ctx, CellRef c, const Color& col) {
    bool ok = col.r >= 0 && col.r <= 255 && col.g >= 0 && col.g <= 255 && col.b >= 0 && col.b <= 255 && col.a >= 0 &&
              col.a <= 1;
    if (!ok) ctx.report(Code::ColorOutOfRange, c, "colour channels must be r, g, b in [0,255] and a in [0,1]");
}

bool goodString(const std::string& s) { return isValidXmlString(s.data(), s.size()); }

void extrasStrings(LayerContext& ctx, CellRef c, const Extras& e) {
    for (const ExtraAttribute& a : e.attributes)
        if (!goodString(a.name) || !goodString(a.value))
            ctx.report(Code::BadString, c, "kept attribute '" + a.name + "' is not valid UTF-8 XML text");
    for (const std::string& s : e.elements)
        if (!goodString(s)) ctx.report(Code::BadString, c, "kept element is not valid UTF-8 XML text");
}

// One animated cycle's labels sorted with their node positions; storage reused by every cycle.
struct LabelScratch {
    std::vector<std::pair<NodeLabel, std::uint32_t>> sorted;
    std::vector<std::uint8_t> repeated;  // per node: null, or the label of an earlier node
};

void nodeLabels(LayerContext& ctx, CellRef c, const AnimatedCycle& cycle, std::size_t which, LabelScratch& s) {
    const auto& nodes = cycle.nodes;
    auto where = [&] { return "animated cycle " + std::to_string(which); };
    s.sorted.clear();
    for (std::uint32_t i = 0; i < nodes.size(); ++i) s.sorted.emplace_back(nodes[i].label, i);
    std::sort(s.sorted.begin(), s.sorted.end());  // by label, then by position
    s.repeated.assign(nodes.size(), 0);
    for (std::size_t k = 0; k < s.sorted.size(); ++k)
        if (s.sorted[k].first == kNullLabel || (k > 0 && s.sorted[k - 1].first == s.sorted[k].first))
            s.repeated[s.sorted[k].second] = 1;
    for (std::uint32_t i = 0; i < nodes.size(); ++i) {
        if (!s.repeated[i]) continue;
        ctx.report(Code::DuplicateNodeLabel, c,
                   where() + ": node label " + std::to_string(nodes[i].label) + " is used twice");
        ctx.markBroken(c);
    }
    auto known = [&](NodeLabel l) {
        auto it = std::lower_bound(s.sorted.begin(), s.sorted.end(), std::make_pair(l, std::uint32_t{0}));
        return it != s.sorted.end() && it->first == l;
    };
    auto link = [&](NodeLabel l, const char* name, NodeLabel from) {
        if (l == kNullLabel || known(l)) return;
        ctx.report(Code::UnresolvedNodeLabel, c,
                   where() + ": node " + std::to_string(from) + " has " + name + " = " + std::to_string(l) +
                       ", which is no node of this animated cycle");
        ctx.markBroken(c);
    };
    for (const AnimatedCycleNode& n : nodes) {
        link(n.previous, "previous", n.label);
        link(n.next, "next", n.label);
        link(n.before, "before", n.label);
        link(n.after, "after", n.label);
        ctx.resolve(c, n.cell, kNodeCell, "an animated-cycle node");
    }
}

bool depthOrder(LayerContext& ctx) {
    const Layer& l = ctx.layer;
    switch (ctx.depthOrder) {
        case DepthOrderProblem::None: return true;
        case DepthOrderProblem::BadOrRepeatedHandle:
            ctx.reportLayer(Code::BadDepthOrder, "the depth order names a cell twice or a cell that does not exist");
            return false;
        case DepthOrderProblem::WrongCount:
            ctx.reportLayer(Code::BadDepthOrder, "the depth order lists " + std::to_string(l.order.size()) +
                                                     " cells, but the layer has " +
                                                     std::to_string(cellsInDepthOrder(l).size()));
            return false;
    }
    return false;
}

void keyVertices(LayerContext& ctx, std::uint32_t begin, std::uint32_t end) {
    for (std::uint32_t i = begin; i < end; ++i) {
        CellRef c{CellKind::KeyVertex, i};
        const KeyVertex& v = ctx.layer.keyVertices[i];
        finite(ctx, c, v.time, "time");
        finite(ctx, c, v.position.x, "position x");
        finite(ctx, c, v.position.y, "position y");
        colorRange(ctx, c, v.color);
        extrasStrings(ctx, c, v.extras);
    }
}

void keyEdges(LayerContext& ctx, std::uint32_t begin, std::uint32_t end) {
    for (std::uint32_t i = begin; i < end; ++i) {
        CellRef c{CellKind::KeyEdge, i};
        const KeyEdge& e = ctx.layer.keyEdges[i];
        finite(ctx, c, e.time, "time");
        if (!e.closed) {
            ctx.resolve(c, e.start, kVertex, "start");
            ctx.resolve(c, e.end, kVertex, "end");
        }
        // +inf exactly when a number of the curve is not finite.
        if (ctx.keyEdgeMagnitude[i] == INFINITY) {
            ctx.report(Code::NonFiniteNumber, c, "the curve holds a number that is not finite");
            ctx.markBroken(c);
        }
        colorRange(ctx, c, e.color);
        extrasStrings(ctx, c, e.extras);
    }
}

void keyFaces(LayerContext& ctx, std::uint32_t begin, std::uint32_t end) {
    for (std::uint32_t i = begin; i < end; ++i) {
        CellRef c{CellKind::KeyFace, i};
        const KeyFace& f = ctx.layer.keyFaces[i];
        finite(ctx, c, f.time, "time");
        for (const Cycle& cy : f.cycles) {
            chainRefs(ctx, c, cy.halfedges, cy.vertex, "a cycle");
            finite(ctx, c, cy.s0, "a cycle's starting point");
        }
        colorRange(ctx, c, f.color);
        extrasStrings(ctx, c, f.extras);
    }
}

void inbetweenVertices(LayerContext& ctx, std::uint32_t begin, std::uint32_t end) {
    for (std::uint32_t i = begin; i < end; ++i) {
        CellRef c{CellKind::InbetweenVertex, i};
        const InbetweenVertex& v = ctx.layer.inbetweenVertices[i];
        ctx.resolve(c, v.before, kVertex, "before");
        ctx.resolve(c, v.after, kVertex, "after");
        colorRange(ctx, c, v.color);
        extrasStrings(ctx, c, v.extras);
    }
}

void inbetweenEdges(LayerContext& ctx, std::uint32_t begin, std::uint32_t end) {
    for (std::uint32_t i = begin; i < end; ++i) {
        CellRef c{CellKind::InbetweenEdge, i};
        const InbetweenEdge& e = ctx.layer.inbetweenEdges[i];
        if (e.closed) {
            chainRefs(ctx, c, e.beforeCycle.halfedges, e.beforeCycle.vertex, "before");
            chainRefs(ctx, c, e.afterCycle.halfedges, e.afterCycle.vertex, "after");
            finite(ctx, c, e.beforeCycle.s0, "the before cycle's starting point");
            finite(ctx, c, e.afterCycle.s0, "the after cycle's starting point");
        } else {
            chainRefs(ctx, c, e.beforePath.halfedges, e.beforePath.vertex, "before");
            chainRefs(ctx, c, e.afterPath.halfedges, e.afterPath.vertex, "after");
            for (Id v : e.start.vertices) ctx.resolve(c, v, kInbetweenVertex, "start");
            for (Id v : e.end.vertices) ctx.resolve(c, v, kInbetweenVertex, "end");
        }
        colorRange(ctx, c, e.color);
        extrasStrings(ctx, c, e.extras);
    }
}

void inbetweenFaces(LayerContext& ctx, std::uint32_t begin, std::uint32_t end) {
    LabelScratch labels;
    for (std::uint32_t i = begin; i < end; ++i) {
        CellRef c{CellKind::InbetweenFace, i};
        const InbetweenFace& f = ctx.layer.inbetweenFaces[i];
        for (Id b : f.beforeFaces) ctx.resolve(c, b, kFace, "before");
        for (Id a : f.afterFaces) ctx.resolve(c, a, kFace, "after");
        for (std::size_t k = 0; k < f.cycles.size(); ++k) nodeLabels(ctx, c, f.cycles[k], k, labels);
        colorRange(ctx, c, f.color);
        extrasStrings(ctx, c, f.extras);
    }
}

}  // namespace

void checkStructure(LayerContext& ctx) {
    const Layer& l = ctx.layer;
    for (const auto& [id, ref] : ctx.index.duplicates()) {
        auto first = ctx.index.find(id);
        ctx.report(Code::DuplicateId, ref, "id " + std::to_string(id) + " is already used by " + ctx.describe(*first),
                   {});
        ctx.markBroken(ref);
    }
    if (!goodString(l.name)) ctx.reportLayer(Code::BadString, "the layer name is not valid UTF-8 XML text");
    // Each cell's checks read only the id index and write only that cell's flags and data.
    runRules(ctx, {{l.keyVertices.size(), keyVertices},
                   {l.keyEdges.size(), keyEdges},
                   {l.keyFaces.size(), keyFaces},
                   {l.inbetweenVertices.size(), inbetweenVertices},
                   {l.inbetweenEdges.size(), inbetweenEdges},
                   {l.inbetweenFaces.size(), inbetweenFaces}});
}

// Runs before the per-layer families: a layer whose depth order is broken cannot be checked.
bool checkDepthOrder(LayerContext& ctx) { return depthOrder(ctx); }

}  // namespace vac::detail
