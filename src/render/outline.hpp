// SPDX-License-Identifier: MIT
// The variable-width outline of a stroke (spec/evaluation.md 6.15): the one geometry both the
// drawables and the SVG renderer use.
#pragma once

#include "vac/render.hpp"

namespace vac::render {

/// The directions of the inner points of a round cap of `capSegments` segments (as
/// RenderOptions, clamped to 0..256), computed once for many strokes.
struct CapArc {
    explicit CapArc(int capSegments);
    int segments = 0;
    std::vector<Vec2> turn;  ///< cos, sin of pi·k/segments for k = 1..segments-1
};

/// Fills `out` (outline rings and caps) for a curve, reusing out's storage.
void strokeOutline(const std::vector<Sample>& curve, bool closed, const CapArc& cap, StrokeShape& out);

}  // namespace vac::render
