// The variable-width outline of a stroke (spec/evaluation.md 6.15): the one geometry both the
// drawables and the SVG renderer use.
#pragma once

#include "vac/render.hpp"

namespace vac::render {

/// Fills `out` (outline rings and caps) for a curve; capSegments as RenderOptions.
void strokeOutline(const std::vector<Sample>& curve, bool closed, int capSegments, StrokeShape& out);

}  // namespace vac::render
