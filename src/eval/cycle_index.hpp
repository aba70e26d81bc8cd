// SPDX-License-Identifier: MIT
// Per animated cycle data the evaluator builds once (spec/evaluation.md 6.10, 6.18): labels
// sorted for lookup, every node's cell and time span, and the before/after chains from the
// starting node n0, which 6.10.1 walks; when a chain is monotone in time the walk becomes a
// binary search with the same result.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "eval/engine.hpp"

namespace vac::detail {

/// What EvalEngine::exactEnds() reads of a key edge (its curve's ends) or a closed inbetween
/// edge (each side's sample 0 and time; the ends blend them at t, 6.9).
struct FixedEnds {
    bool closed = false;
    Vec2 first, last;
    double tb = 0.0, ta = 0.0;
};
/// The ends at t, bit for bit those of exactEnds().
bool endsAt(const FixedEnds& f, double t, Vec2& first, Vec2& last);

struct NodeView {
    CellRef cell;
    TimeSpan span;
    bool ok = false;
    bool isVertex = false;
    bool proven = false;  // an edge that EvalEngine::provenFinite() accepts
    bool fixed = false;   // a proven edge whose ends are `ends` (not an open inbetween edge)
    FixedEnds ends;
};

struct CycleIndex {
    std::vector<std::pair<NodeLabel, std::uint32_t>> labels;  // sorted by label, stable
    std::vector<NodeView> view;
    bool resolved = true;                                // every node names a vertex or edge with a time span
    std::vector<std::uint32_t> afterChain, beforeChain;  // from n0, n0 excluded
    bool afterMonotone = false, beforeMonotone = false;

    /// Node index of a label, -1 for none (a duplicated label names its first node).
    long find(NodeLabel l) const;
};

/// The storage an animated-cycle walk works in. Its owner (the slice of one time, the
/// validator's worker for a range of faces, one faceCycles() call) passes it to every walk
/// it makes, so that walks at many times allocate nothing once warm and the memory goes with
/// the owner; the engine itself keeps none, so one engine serves several threads at once.
struct WalkScratch {
    std::vector<long> orbit;
    std::vector<std::pair<Vec2, Vec2>> ends;             // per piece
    std::vector<bool> inbetween;                         // per piece
    std::vector<std::pair<std::size_t, Vec2>> vertexAt;  // vertex before piece k
    std::vector<Sample> curve;
};

/// Reuses `out`'s storage.
void buildCycleIndex(const EvalEngine& ev, const AnimatedCycle& cycle, CycleIndex& out);

}  // namespace vac::detail
