// SPDX-License-Identifier: MIT
// The distance of two points, as std::hypot gives it (junction gaps 6.10.4, tolerances 11.7).
// Two zero differences, the usual case at the junctions of a valid VAC, give the +0 that
// hypot returns for them, without the library call (the costliest step of these checks).
#pragma once

#include <cmath>

#include "vac/types.hpp"

namespace vac::detail {

inline double distance(double dx, double dy) {
    if (dx == 0.0 && dy == 0.0) return 0.0;
    return std::hypot(dx, dy);
}
inline double distance(Vec2 a, Vec2 b) { return distance(a.x - b.x, a.y - b.y); }

}  // namespace vac::detail
