// SPDX-License-Identifier: MIT
// Rules shared by every cell that holds a path or a cycle (spec 3.5, 3.6): chaining, the
// three kinds of cycle, and membership of a cell in a chain (temporal boundaries, 3.8).
#pragma once

#include <optional>
#include <vector>

#include "validate/context.hpp"

namespace vac::detail {

/// What a checked path or cycle resolves to: its end vertices (equal for a cycle) and time.
struct ChainInfo {
    Id start = 0;
    Id end = 0;
    double time = 0.0;
};

/// Checks a path (`cycle` false) or a cycle held by `owner`, which must not be broken.
/// Reports PATH_CLOSED_EDGE, PATH_NOT_CHAINED, CYCLE_MIXED_HALFEDGES or CYCLE_NOT_CHAINED and
/// marks the owner broken. Returns nothing after an error, or silently (the owner is marked
/// broken, not blamed) when a cell of the chain is itself broken (cascade suppression).
std::optional<ChainInfo> checkChain(LayerContext& ctx, CellRef owner, const std::vector<Halfedge>& hs, Id vertex,
                                    bool cycle, const char* what);

/// Start and end vertex of an open key edge traversed forward or backward.
inline Id halfedgeStart(const KeyEdge& e, bool forward) { return forward ? e.start : e.end; }
inline Id halfedgeEnd(const KeyEdge& e, bool forward) { return forward ? e.end : e.start; }

/// True when `cell` is a cell of the chain: one of its edges, their vertices, or its vertex.
bool chainContains(const LayerContext& ctx, const std::vector<Halfedge>& hs, Id vertex, Id cell);

}  // namespace vac::detail
