// SPDX-License-Identifier: MIT
#include "vac/document.hpp"

namespace vac {

const char* cellTypeName(CellType type) noexcept {
    switch (type) {
// clang-format off
#define VAC_CELL_TYPE(Type, Kind, closed, xmlName) \
    case CellType::Type: return xmlName;
#include "vac/cells.def"
        // clang-format on
    }
    return "?";
}

CellType Layer::typeOf(CellRef ref) const {
    return visit(*this, ref, [&](const auto& c) {
        using C = std::decay_t<decltype(c)>;
        constexpr bool edge = std::is_same_v<C, KeyEdge> || std::is_same_v<C, InbetweenEdge>;
        if constexpr (edge) return cellTypeOf(ref.kind, c.closed);
        else return cellTypeOf(ref.kind, false);
    });
}

std::size_t Document::cellCount() const {
    std::size_t n = 0;
    for (const Layer& l : layers) n += l.cellCount();
    return n;
}

}  // namespace vac
