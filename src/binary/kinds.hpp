// SPDX-License-Identifier: MIT
// The binary encoding's side of vac/cells.def: for each storage kind, the Layer field that
// holds its cells (spec/vac.proto) and the name of its message.
#pragma once

#include <cstdint>

#include "vac/document.hpp"

namespace vac::binary {

inline constexpr PerKind<const char*> kCellField = {{
#define VAC_CELL_KIND(Kind, member, Spatial, Temporal, vecName, pbField, pbNumber, pbMessage) pbField,
#include "vac/cells.def"
}};
inline constexpr PerKind<const char*> kCellMessage = {{
#define VAC_CELL_KIND(Kind, member, Spatial, Temporal, vecName, pbField, pbNumber, pbMessage) pbMessage,
#include "vac/cells.def"
}};
inline constexpr PerKind<std::uint32_t> kCellFieldNumber = {{
#define VAC_CELL_KIND(Kind, member, Spatial, Temporal, vecName, pbField, pbNumber, pbMessage) pbNumber,
#include "vac/cells.def"
}};

// The cell fields are numbered consecutively in kind order: a field number is a cell field
// when it falls in [kFirstCellField, kLastCellField], and kindOfField gives its kind.
inline constexpr std::uint32_t kFirstCellField = kCellFieldNumber[CellKind::KeyVertex];
inline constexpr std::uint32_t kLastCellField = kCellFieldNumber[CellKind::InbetweenFace];
constexpr bool cellFieldsConsecutive() {
    for (int i = 0; i < 6; ++i)
        if (kCellFieldNumber.slots[i] != kFirstCellField + static_cast<std::uint32_t>(i)) return false;
    return true;
}
static_assert(cellFieldsConsecutive(), "the cell fields of Layer must be numbered in kind order");
constexpr bool isCellField(std::uint64_t field) { return field >= kFirstCellField && field <= kLastCellField; }
constexpr CellKind kindOfField(std::uint64_t field) { return kCellKinds[field - kFirstCellField]; }

}  // namespace vac::binary
