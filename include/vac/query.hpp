// SPDX-License-Identifier: MIT
// Queries a tool needs on a layer: cell by id, time span, boundary, star, cells at time t.
#pragma once

#include <optional>
#include <utility>
#include <vector>

#include "vac/document.hpp"

VAC_API_BEGIN
namespace vac {

/// Resolves ids of one layer to handles in O(1). Build it once per layer; it is
/// invalidated by any change to the layer's arrays.
class IdIndex {
public:
    IdIndex() = default;
    explicit IdIndex(const Layer& layer);  ///< Indexes every cell of the layer (O(n)).
    /// The cell with this id, if any (the first one when the id is duplicated). Inline: it is
    /// the validator's and evaluator's innermost operation.
    std::optional<CellRef> find(Id id) const {
        if (dense_) {
            if (id >= table_.size() || table_[id] == 0) return std::nullopt;
            std::uint64_t v = table_[id] - 1;
            return CellRef{static_cast<CellKind>(v >> 32), static_cast<std::uint32_t>(v & 0xFFFFFFFFu)};
        }
        return findSparse(id);
    }
    /// Ids used by more than one cell, with the handles of the later uses.
    const std::vector<std::pair<Id, CellRef>>& duplicates() const { return duplicates_; }

private:
    static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;
    bool dense_ = true;
    std::vector<std::uint64_t> table_;  // dense: id -> packed ref + 1; sparse: open addressing
    std::vector<Id> keys_;
    std::vector<std::pair<Id, CellRef>> duplicates_;
    void insert(Id id, CellRef ref);
    std::optional<CellRef> findSparse(Id id) const;
};

/// Closed time interval [first, last]; key cells have first == last.
struct TimeSpan {
    double first = 0.0;  ///< start
    double last = 0.0;   ///< end
};

/// Time of a key cell, or the (before, after) times of an inbetween cell derived from its
/// boundary (spec 4.2). Empty when a reference needed for it does not resolve.
std::optional<TimeSpan> timeSpan(const Layer& layer, const IdIndex& index, CellRef ref);

/// Does the cell exist at t? Key cells exactly at their time, inbetween cells on the open
/// interval between their before and after times (spec 4.1).
bool existsAt(const Layer& layer, const IdIndex& index, CellRef ref, double t);

/// The cells a cell's definition references (its boundary, spec 3.3), each once, in the
/// order they are first referenced. Unresolved ids are skipped.
std::vector<CellRef> boundary(const Layer& layer, const IdIndex& index, CellRef ref);

/// A set of cell kinds: bit kindSlot(k) for each kind k in it.
using CellKindSet = unsigned;
/// The set that holds only `k` (one of the six kinds).
constexpr CellKindSet kindSet(CellKind k) { return 1u << kindSlot(k); }

/// Calls f(id, kinds) for each id the definition of cell `ref` references (spec 3.2), in the
/// order boundary() meets them, whether it resolves or not; `kinds` is the set of kinds the
/// reference may name (an open key edge's `start`: key vertices). Nothing for a handle that
/// names no cell. The one description of what a cell references: boundary() and the time
/// index's range reader both walk it.
template <class F>
void forEachReference(const Layer& layer, CellRef ref, F&& f) {
    constexpr CellKindSet kv = kindSet(CellKind::KeyVertex), ke = kindSet(CellKind::KeyEdge),
                          kf = kindSet(CellKind::KeyFace), iv = kindSet(CellKind::InbetweenVertex),
                          ie = kindSet(CellKind::InbetweenEdge);
    if (!layer.contains(ref)) return;
    auto chain = [&](const std::vector<Halfedge>& hs, Id vertex) {
        if (hs.empty()) f(vertex, kv);
        for (const Halfedge& h : hs) f(h.edge, ke);
    };
    switch (ref.kind) {
        case CellKind::KeyVertex: break;
        case CellKind::KeyEdge: {
            const KeyEdge& c = layer.keyEdges[ref.index];
            if (!c.closed) f(c.start, kv), f(c.end, kv);
            break;
        }
        case CellKind::KeyFace:
            for (const Cycle& cy : layer.keyFaces[ref.index].cycles) chain(cy.halfedges, cy.vertex);
            break;
        case CellKind::InbetweenVertex: {
            const InbetweenVertex& c = layer.inbetweenVertices[ref.index];
            f(c.before, kv), f(c.after, kv);
            break;
        }
        case CellKind::InbetweenEdge: {
            const InbetweenEdge& c = layer.inbetweenEdges[ref.index];
            if (c.closed) {
                chain(c.beforeCycle.halfedges, c.beforeCycle.vertex);
                chain(c.afterCycle.halfedges, c.afterCycle.vertex);
            } else {
                chain(c.beforePath.halfedges, c.beforePath.vertex);
                chain(c.afterPath.halfedges, c.afterPath.vertex);
                for (Id v : c.start.vertices) f(v, iv);
                for (Id v : c.end.vertices) f(v, iv);
            }
            break;
        }
        case CellKind::InbetweenFace: {
            const InbetweenFace& c = layer.inbetweenFaces[ref.index];
            for (Id id : c.beforeFaces) f(id, kf);
            for (Id id : c.afterFaces) f(id, kf);
            for (const AnimatedCycle& ac : c.cycles)
                for (const AnimatedCycleNode& n : ac.nodes) f(n.cell, kv | ke | iv | ie);
            break;
        }
    }
}

/// Inverse of boundary(): for every cell, the cells whose boundary contains it.
class StarIndex {
public:
    StarIndex(const Layer& layer,
              const IdIndex& index);  ///< Indexes the star of every cell (O(n)); keeps no reference to its arguments.
    const std::vector<CellRef>& star(
        CellRef ref) const;  ///< The cells whose boundary contains `ref` (empty for a handle that names no cell).

private:
    PerKind<std::vector<std::vector<CellRef>>> star_;
};

/// Sorted distinct times of all key cells of the layer.
std::vector<double> keyTimes(const Layer& layer);

/// Whether a layer's depth order names every cell exactly once (spec 3.10), and if not, the
/// first way it fails (the validator's BAD_DEPTH_ORDER).
enum class DepthOrderProblem : std::uint8_t { None, BadOrRepeatedHandle, WrongCount };
DepthOrderProblem depthOrderProblem(const Layer& layer);

/// The cells in depth order, each once, for any order: handles that name no cell skipped, a
/// repeated cell at its first place, unlisted cells after the others in array order (the
/// XML writer's order, spec 7.10). Equal to `order` when it has no problem.
std::vector<CellRef> cellsInDepthOrder(const Layer& layer);

/// Cells alive at time t, in depth order. O(n) scan; the evaluator has an interval index.
std::vector<CellRef> cellsAt(const Layer& layer, const IdIndex& index, double t);

}  // namespace vac
VAC_API_END
