// SVG rendering of a slice (spec/evaluation.md 6.15, informative): key edges as filled
// variable-width outlines (round caps on open edges), key faces filled with their winding
// rule, cells in depth order, layers bottom to top, the canvas as the viewBox.
#pragma once

#include <string>
#include <vector>

#include "vac/document.hpp"

VAC_API_BEGIN
namespace vac {

struct SvgOptions {
    bool background = true;  ///< draw layer background colours
    int decimals = 3;        ///< digits after the point in coordinates
};

/// SVG of a document's key cells (normally a slice; inbetween cells are not drawn).
std::string renderSvg(const Document& slice, const SvgOptions& options = {});

/// One frame of a contact sheet.
struct ContactFrame {
    const Document* slice = nullptr;
    double time = 0.0;
};

/// Several slices side by side in one SVG, in rows of `columns`, each labelled with its time
/// (like the film strips of the paper's figures).
std::string renderContactSheet(const std::vector<ContactFrame>& frames, int columns = 6,
                               const SvgOptions& options = {});

}  // namespace vac
VAC_API_END
