// SPDX-License-Identifier: MIT
// SVG geometry for the SVG reader: affine transforms, path data, flattening (spec 13.5).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "vac/types.hpp"

namespace vac::svgin {

/// x' = a x + c y + e, y' = b x + d y + f (SVG's matrix(a b c d e f)).
struct Matrix {
    double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
    Vec2 apply(Vec2 p) const { return {a * p.x + c * p.y + e, b * p.x + d * p.y + f}; }
    /// this · m: m applied first.
    Matrix operator*(const Matrix& m) const;
    /// The factor lengths scale by (square root of |determinant|).
    double scale() const;
    /// The largest factor a length can scale by (an upper bound of the largest singular value).
    double maxScale() const;
};

/// Parses a `transform` list; false (with `why`) on a syntax error.
bool parseTransform(std::string_view text, Matrix& out, std::string& why);

/// One flattened subpath in final coordinates.
struct Polyline {
    std::vector<Vec2> points;
    bool closed = false;
};

/// Flattens path data through `m` within `tolerance` into `subpaths` (empty on entry), making
/// at most about `budget` points. Returns false when the data has an error or the budget runs
/// out; `subpaths` then holds what came before and `why` says what happened.
bool flattenPath(std::string_view d, const Matrix& m, double tolerance, std::size_t budget,
                 std::vector<Polyline>& subpaths, std::string& why);

/// Path data of an ellipse (cx, cy, rx, ry) as two arcs, and of a rounded rectangle.
std::string ellipsePath(double cx, double cy, double rx, double ry);
std::string rectPath(double x, double y, double w, double h, double rx, double ry);

}  // namespace vac::svgin
