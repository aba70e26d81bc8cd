// Per animated cycle data the evaluator builds once (spec/evaluation.md 6.10, 6.18): labels
// sorted for lookup, every node's cell and time span, and the before/after chains from the
// starting node n0, which 6.10.1 walks; when a chain is monotone in time the walk becomes a
// binary search with the same result.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "vac/eval.hpp"

namespace vac::detail {

struct NodeView {
    CellRef cell;
    TimeSpan span;
    bool ok = false;
    bool isVertex = false;
};

struct CycleIndex {
    std::vector<std::pair<NodeLabel, std::uint32_t>> labels;  // sorted by label, stable
    std::vector<NodeView> view;
    bool resolved = true;  // every node names a vertex or edge with a time span
    std::vector<std::uint32_t> afterChain, beforeChain;  // from n0, n0 excluded
    bool afterMonotone = false, beforeMonotone = false;

    /// Node index of a label, -1 for none (a duplicated label names its first node).
    long find(NodeLabel l) const;
};

void buildCycleIndex(const Evaluator& ev, const AnimatedCycle& cycle, CycleIndex& out);

}  // namespace vac::detail
