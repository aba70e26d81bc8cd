// SPDX-License-Identifier: MIT
// One cell of each type: what a reader fills from an element's attributes, in any order,
// before the element's type decides which one becomes a cell of the document.
#pragma once

#include <tuple>

#include "vac/document.hpp"

namespace vac::detail {

struct CellScratch {
    std::tuple<KeyVertex, KeyEdge, KeyFace, InbetweenVertex, InbetweenEdge, InbetweenFace> cells;
    template <class C>
    C& get() {
        return std::get<C>(cells);
    }
    // Calls f on the scratch cell stored as `kind`.
    template <class F>
    decltype(auto) visit(CellKind kind, F&& f) {
        return visitKind(kind, [&](auto tag) -> decltype(auto) { return f(get<typename decltype(tag)::type>()); });
    }
};

}  // namespace vac::detail
