// SPDX-License-Identifier: MIT
// SVG rendering of a slice (spec/evaluation.md 6.15, informative): key edges as filled
// variable-width outlines (round caps on open edges), key faces filled with their winding
// rule, cells in depth order, layers bottom to top, the canvas as the viewBox.
#pragma once

#include <string>
#include <vector>

#include "vac/document.hpp"
#include "vac/write.hpp"

VAC_API_BEGIN
namespace vac {

/// How the SVG is written.
struct SvgOptions {
    bool background = true;  ///< draw layer background colours
    int decimals = 3;        ///< digits after the point in coordinates
};

/// SVG of a document's key cells (normally a slice; inbetween cells are not drawn), appended
/// to `out`. Refuses, appending nothing, a document whose key cells hold a number that is not
/// finite or whose outlines overflow (UNWRITABLE_VALUE, spec 7.11).
WriteResult renderSvg(const Document& slice, const SvgOptions& options, std::string& out);

/// One frame of a contact sheet.
struct ContactFrame {
    const Document* slice = nullptr;  ///< the slice drawn (must outlive the call)
    double time = 0.0;                ///< its label
};

/// Several slices side by side in one SVG, in rows of `columns`, each labelled with its time
/// (like the film strips of the paper's figures), appended to `out`; refused as renderSvg().
WriteResult renderContactSheet(const std::vector<ContactFrame>& frames, int columns, const SvgOptions& options,
                               std::string& out);

}  // namespace vac
VAC_API_END
