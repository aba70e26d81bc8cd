// A hint to start loading memory that a loop reads a few iterations later. Cells keep their
// curves, chains and animated vertices in heap blocks of their own, so at large sizes a pass
// over a layer waits on memory latency, not bandwidth; loading ahead overlaps the waits.
// No effect on any result.
#pragma once

#include <cstddef>
#include <vector>

#include "vac/document.hpp"

namespace vac::detail {

inline void prefetch(const void* p) {
#if defined(__GNUC__) || defined(__clang__)
    __builtin_prefetch(p);
#else
    (void)p;
#endif
}

/// How far ahead the passes over a layer's cell arrays load.
inline constexpr std::size_t kPrefetchAhead = 4;

/// The first line of each heap block a cell owns (empty vectors give null, which is fine:
/// a prefetch never faults).
inline void prefetchHeap(const KeyEdge& e) { prefetch(e.curve.data()); }
inline void prefetchHeap(const KeyFace& f) { prefetch(f.cycles.data()); }
inline void prefetchHeap(const InbetweenEdge& e) {
    prefetch(e.beforePath.halfedges.data());
    prefetch(e.afterPath.halfedges.data());
    prefetch(e.beforeCycle.halfedges.data());
    prefetch(e.afterCycle.halfedges.data());
    prefetch(e.start.vertices.data());
    prefetch(e.end.vertices.data());
}
inline void prefetchHeap(const InbetweenFace& f) {
    prefetch(f.beforeFaces.data());
    prefetch(f.afterFaces.data());
    prefetch(f.cycles.data());
}

/// In a pass over `cells` at index i: loads what cell i + kPrefetchAhead owns.
template <class Cell>
void prefetchAhead(const std::vector<Cell>& cells, std::size_t i) {
    if (i + kPrefetchAhead < cells.size()) prefetchHeap(cells[i + kPrefetchAhead]);
}

}  // namespace vac::detail
