// SPDX-License-Identifier: MIT
// Static geometry (spec 5.1-5.3, 3.6): every curve has samples with non-negative widths,
// open key edges start and end on their vertices and closed key edges end where they start
// (within the tolerance of spec 5.3), and every cycle's starting point s0 is in [0, 1).
// Non-finite numbers are reported by the structural rules, which mark the cell broken.
#include <algorithm>
#include <cmath>
#include <string>

#include "eval/distance.hpp"
#include "validate/context.hpp"

namespace vac::detail {

namespace {

// Two points agree when their distance is at most tolerance * max(1, |x|, |y|) of the
// reference point (spec 5.3, invariants.md 11.6): relative for large coordinates, absolute near the origin.
bool near(double x, double y, double rx, double ry, double tolerance) {
    double scale = std::max({1.0, std::fabs(rx), std::fabs(ry)});
    return distance(x - rx, y - ry) <= tolerance * scale;
}

// `what` names the cycle in the message; it is built only for a report.
template <class What>
void startingPoint(LayerContext& ctx, CellRef c, const Cycle& cy, const What& what) {
    if (!std::isfinite(cy.s0) || (cy.s0 >= 0.0 && cy.s0 < 1.0)) return;
    ctx.report(Code::StartOutOfRange, c, what() + " has starting point s0 = " + num(cy.s0) + ", not in [0, 1)");
}

void keyEdges(LayerContext& ctx, std::uint32_t begin, std::uint32_t end) {
    const Layer& l = ctx.layer;
    const double tol = ctx.options.tolerance;
    for (std::uint32_t i = begin; i < end; ++i) {
        CellRef c{CellKind::KeyEdge, i};
        const KeyEdge& e = l.keyEdges[i];
        if (ctx.broken(c)) continue;  // non-finite samples, unresolved vertices, read errors
        if (e.curve.empty()) {
            ctx.report(Code::EmptyCurve, c, "the curve has no sample");
            continue;
        }
        std::size_t negative = ctx.negativeWidths[i];
        if (negative)
            ctx.report(
                Code::NegativeWidth, c,
                std::to_string(negative) + " of " + std::to_string(e.curve.size()) + " samples have a negative width");
        const Sample& a = e.curve.front();
        const Sample& b = e.curve.back();
        if (e.closed) {
            if (!near(b.x, b.y, a.x, a.y, tol))
                ctx.report(Code::CurveNotClosed, c,
                           "the last sample (" + num(b.x) + ", " + num(b.y) + ") is not the first sample (" + num(a.x) +
                               ", " + num(a.y) + ")",
                           {}, e.time);
            continue;
        }
        for (bool atStart : {true, false}) {
            Id vid = atStart ? e.start : e.end;
            auto v = ctx.lookup(vid, {CellKind::KeyVertex});
            if (!v || ctx.broken(*v)) continue;
            const Vec2& p = l.keyVertices[v->index].position;
            const Sample& s = atStart ? a : b;
            if (near(s.x, s.y, p.x, p.y, tol)) continue;
            ctx.report(Code::EdgeEndOffVertex, c,
                       std::string(atStart ? "the first" : "the last") + " sample (" + num(s.x) + ", " + num(s.y) +
                           ") is not on " + (atStart ? "start" : "end") + " vertex " + std::to_string(vid) + " at (" +
                           num(p.x) + ", " + num(p.y) + ")",
                       {vid}, e.time);
        }
    }
}

void keyFaces(LayerContext& ctx, std::uint32_t begin, std::uint32_t end) {
    for (std::uint32_t i = begin; i < end; ++i) {
        const KeyFace& f = ctx.layer.keyFaces[i];
        for (std::size_t k = 0; k < f.cycles.size(); ++k)
            startingPoint(ctx, CellRef{CellKind::KeyFace, i}, f.cycles[k],
                          [k] { return "cycle " + std::to_string(k); });
    }
}

void inbetweenEdges(LayerContext& ctx, std::uint32_t begin, std::uint32_t end) {
    for (std::uint32_t i = begin; i < end; ++i) {
        const InbetweenEdge& e = ctx.layer.inbetweenEdges[i];
        if (!e.closed) continue;
        startingPoint(ctx, CellRef{CellKind::InbetweenEdge, i}, e.beforeCycle,
                      [] { return std::string("the before cycle"); });
        startingPoint(ctx, CellRef{CellKind::InbetweenEdge, i}, e.afterCycle,
                      [] { return std::string("the after cycle"); });
    }
}

}  // namespace

// Nothing here marks a cell broken.
void checkGeometry(LayerContext& ctx, const std::function<void()>& alongside) {
    const Layer& l = ctx.layer;
    runRules(ctx,
             {{l.keyEdges.size(), keyEdges}, {l.keyFaces.size(), keyFaces}, {l.inbetweenEdges.size(), inbetweenEdges}},
             alongside);
}

}  // namespace vac::detail
