// SPDX-License-Identifier: MIT
// What kept unknown content (spec 7.4) must be so that the XML writer can write it and every
// reader read it back equal (7.11): the binary reader checks it on reading, every writer before
// writing. One place for both.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "vac/document.hpp"

namespace vac::detail {

// The attribute names the XML writer emits for an element: a kept attribute must not use
// one. Outside cells a space-separated list; for a cell, its type's attributes (cells.def).
struct KnownNames {
    const char* list = "";
    bool cell = false;
    CellType type = CellType::KeyVertex;
    KnownNames(const char* l) : list(l) {}
    KnownNames(CellType t) : cell(true), type(t) {}
    bool has(std::string_view name) const;
};

inline constexpr const char* kDocumentAttributes = "version";
inline constexpr const char* kPlaybackAttributes = "start end fps mode subframes";
inline constexpr const char* kCanvasAttributes = "x y width height";
inline constexpr const char* kLayerAttributes = "name visible";
inline constexpr const char* kBackgroundAttributes = "color image position size repeat opacity hold";

// Why a kept attribute named `name` cannot be written on an element with `known` attributes
// after the first `before` kept attributes of `kept`; empty when it can.
std::string keptAttributeProblem(std::string_view name, const KnownNames& known,
                                 const std::vector<ExtraAttribute>& kept, std::size_t before);

// Why `text` is not exactly one well-formed XML 1.0 element (spec 7.1) that a writer can
// write verbatim; empty when it is.
std::string keptElementProblem(std::string_view text);

}  // namespace vac::detail
