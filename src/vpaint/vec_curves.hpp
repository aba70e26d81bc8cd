// SPDX-License-Identifier: MIT
// Curves that VPaint keeps as they are written (appendix A.3.4): VPaint cleans and subdivides
// every curve when it loads a file; the exporter writes curves that are fixed points of that.
#pragma once

#include <vector>

#include "vac/types.hpp"

namespace vac::detail {

/// VPaint's sampling step and the distances of its load-time cleaning (appendix A.3.4).
inline constexpr double kVecStep = 5.0;

/// What makeVpaintStable did to a curve.
struct StableCurve {
    std::vector<Sample> samples;
    bool split = false;    ///< samples added on straight segments (the polyline is unchanged)
    bool thinned = false;  ///< samples removed (the polyline changed)
    double moved = 0.0;    ///< largest distance of a removed sample to the curve written
};

/// True when VPaint's load-time rule (cleaning, then subdivision) leaves `c` as it is, within
/// the six significant digits VPaint writes: every curve VPaint itself saved passes.
bool vpaintKeeps(const std::vector<Sample>& c, bool closed);

/// A curve VPaint keeps (appendix A.3.4.2): `c` itself when vpaintKeeps(c), else the samples
/// of `c` at least kVecStep / 2 from the previous one kept (the last at least kVecStep / 4
/// from the one before it), with segments longer than kVecStep split into equal pieces on
/// their straight line. The first and last samples are always kept.
StableCurve makeVpaintStable(const std::vector<Sample>& c, bool closed);

}  // namespace vac::detail
