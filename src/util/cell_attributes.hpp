// SPDX-License-Identifier: MIT
// The XML attributes of each cell type as bit sets, built from vac/cells.def: which a type
// allows, which it requires (spec 7.5), and the names of the bits. Shared by the XML reader
// and the binary decoder (a kept attribute must not reuse a name its element defines).
#pragma once

#include <cstddef>
#include <string_view>

#include "vac/document.hpp"

namespace vac::detail {

enum CellAttributeIndex : unsigned {
#define VAC_CELL_ATTRIBUTE_NAME(name) kAttrIndex_##name,
#include "vac/cells.def"
    kCellAttributeCount
};

// One bit per attribute name: A_id, A_time, ...
namespace attr {
#define VAC_CELL_ATTRIBUTE_NAME(name) constexpr unsigned A_##name = 1u << kAttrIndex_##name;
#include "vac/cells.def"
}  // namespace attr

struct CellSpec {
    unsigned allowed = 0;
    unsigned required = 0;
};

constexpr CellSpec cellSpecOf(CellType t) {
    CellSpec s;
#define VAC_CELL_ATTRIBUTE(Type, name, Syntax, isRequired) \
    if (t == CellType::Type) {                             \
        s.allowed |= attr::A_##name;                       \
        if (isRequired) s.required |= attr::A_##name;      \
    }
#include "vac/cells.def"
    return s;
}

inline constexpr CellSpec kCellSpecs[] = {
#define VAC_CELL_TYPE(Type, Kind, closed, xmlName) cellSpecOf(CellType::Type),
#include "vac/cells.def"
};

inline const CellSpec& specOf(CellType t) { return kCellSpecs[static_cast<int>(t)]; }

inline constexpr const char* kCellAttributeNames[] = {
#define VAC_CELL_ATTRIBUTE_NAME(name) #name,
#include "vac/cells.def"
};

// name == lit, comparing no further than the first difference (so never past name's NUL);
// with a literal the compiler unrolls it, unlike a call to strcmp.
template <std::size_t N>
bool sameName(const char* name, const char (&lit)[N]) {
    for (std::size_t i = 0; i < N; ++i)
        if (name[i] != lit[i]) return false;
    return true;
}

// The bit of an attribute name, 0 when no cell element defines it.
inline unsigned attributeBit(const char* name) {
#define VAC_CELL_ATTRIBUTE_NAME(n) \
    if (sameName(name, #n)) return attr::A_##n;
#include "vac/cells.def"
    return 0;
}
inline unsigned attributeBit(std::string_view name) {
#define VAC_CELL_ATTRIBUTE_NAME(n) \
    if (name == #n) return attr::A_##n;
#include "vac/cells.def"
    return 0;
}

// The name of one bit.
inline const char* attributeName(unsigned bit) {
    for (unsigned i = 0; i < kCellAttributeCount; ++i)
        if (bit == (1u << i)) return kCellAttributeNames[i];
    return "?";
}

}  // namespace vac::detail
