// SPDX-License-Identifier: MIT
// Strokes are filled outlines: every sample is offset by half its width along the normal of
// the bisector of its two segments, as VPaint draws them (spec 6.15).
#include "render/outline.hpp"

#include <algorithm>
#include <cmath>

namespace vac::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

// Consecutive duplicate points removed (they have no direction); a duplicate keeps the
// larger width.
void distinct(const std::vector<Sample>& c, std::vector<Sample>& d) {
    d.clear();
    d.reserve(c.size());
    for (const Sample& s : c)
        if (d.empty() || s.x != d.back().x || s.y != d.back().y) d.push_back(s);
        else d.back().width = std::max(d.back().width, s.width);
}

// The plain square root is several times faster than std::hypot; hypot only where the
// squares would overflow or underflow.
Vec2 unit(double x, double y) {
    double q = x * x + y * y;
    if (q > 1e-290 && q < 1e290) {
        double r = 1 / std::sqrt(q);  // one division for both coordinates
        return Vec2{x * r, y * r};
    }
    double l = std::hypot(x, y);
    return l > 0 ? Vec2{x / l, y / l} : Vec2{0, 0};
}

double halfWidth(const Sample& s) { return std::max(0.0, std::isfinite(s.width) ? s.width : 0.0) / 2; }

// The bisector of two unit directions (the join), or one of them at a reversal or an open end.
Vec2 bisector(Vec2 din, Vec2 dout) {
    Vec2 d = unit(din.x + dout.x, din.y + dout.y);
    if (d.x == 0 && d.y == 0) d = (din.x != 0 || din.y != 0) ? din : dout;
    return d;
}

// The half circle of radius h around c from c + h·n to c − h·n through c + h·d, without its
// two ends: one point per entry of `turn` (cos, sin of the angles), written from `at`.
void arc(Vec2* at, const Sample& c, Vec2 n, Vec2 d, double h, const std::vector<Vec2>& turn) {
    for (const Vec2& cs : turn) *at++ = Vec2{c.x + h * (cs.x * n.x + cs.y * d.x), c.y + h * (cs.x * n.y + cs.y * d.y)};
}

bool hasDuplicates(const std::vector<Sample>& c) {
    for (std::size_t i = 1; i < c.size(); ++i)
        if (c[i].x == c[i - 1].x && c[i].y == c[i - 1].y) return true;
    return false;
}

}  // namespace

// Writes into out's storage (reused from one frame to the next): no scratch allocation but
// for curves with repeated points.
CapArc::CapArc(int capSegments) : segments(std::clamp(capSegments, 0, 256)) {
    for (int k = 1; k < segments; ++k) {
        double a = kPi * k / segments;
        turn.push_back(Vec2{std::cos(a), std::sin(a)});
    }
}

void strokeOutline(const std::vector<Sample>& curve, bool closedEdge, const CapArc& cap, StrokeShape& out) {
    out.caps.clear();
    const int capSegments = cap.segments;
    std::vector<Sample> copy;
    if (hasDuplicates(curve)) distinct(curve, copy);
    const std::vector<Sample>& p = copy.empty() ? curve : copy;
    const std::size_t n = p.size();
    if (n == 0) {
        out.outline.clear();
        return;
    }
    const bool closed = closedEdge && n > 2;
    if (!closed) {  // round caps; a single point is a dot
        out.caps.push_back(Disc{{p.front().x, p.front().y}, halfWidth(p.front())});
        if (n >= 2) out.caps.push_back(Disc{{p.back().x, p.back().y}, halfWidth(p.back())});
    }
    if (n < 2) {  // a dot: with capSegments, its disc as a polygon
        double h = halfWidth(p[0]);
        out.outline.resize(capSegments > 0 && h > 0 ? 1 : 0);
        if (out.outline.empty()) return;
        std::vector<Vec2>& ring = out.outline[0];
        ring.resize(2 * static_cast<std::size_t>(capSegments));
        for (int k = 0; k < 2 * capSegments; ++k) {
            double a = kPi * k / capSegments;
            ring[static_cast<std::size_t>(k)] = Vec2{p[0].x + h * std::cos(a), p[0].y + h * std::sin(a)};
        }
        return;
    }
    // Sample i is offset along the normal of the bisector of its segments; for a closed
    // curve the last sample (a copy of the first) is left out.
    const std::size_t m = closed ? n - 1 : n;
    const double h0 = halfWidth(p[0]), h1 = halfWidth(p[n - 1]);
    const std::size_t a0 = !closed && capSegments > 0 && h0 > 0 ? static_cast<std::size_t>(capSegments) - 1 : 0;
    const std::size_t a1 = !closed && capSegments > 0 && h1 > 0 ? static_cast<std::size_t>(capSegments) - 1 : 0;
    out.outline.resize(closed ? 2 : 1);
    Vec2* left;
    Vec2* right;  // right[i] is written at right - i: the right side runs backward
    if (closed) {
        out.outline[0].resize(m);
        out.outline[1].resize(m);
        left = out.outline[0].data();
        right = out.outline[1].data() + (m - 1);
    } else {
        out.outline[0].resize(2 * n + a0 + a1);
        left = out.outline[0].data();
        right = left + n + a1 + (n - 1);
    }
    const Vec2 first = unit(p[1].x - p[0].x, p[1].y - p[0].y);
    Vec2 din = closed ? unit(p[0].x - p[n - 2].x, p[0].y - p[n - 2].y) : Vec2{0, 0};
    Vec2 dout = first, d0{0, 0}, dn{0, 0};
    for (std::size_t i = 0; i < m; ++i) {
        if (i > 0) {
            din = dout;
            if (i + 1 < n) dout = unit(p[i + 1].x - p[i].x, p[i + 1].y - p[i].y);
            else dout = closed ? first : Vec2{0, 0};
        }
        Vec2 d = bisector(din, dout);
        if (i == 0) d0 = d;
        if (i + 1 == n) dn = d;
        double h = halfWidth(p[i]);
        left[i] = Vec2{p[i].x - d.y * h, p[i].y + d.x * h};
        *(right - i) = Vec2{p[i].x + d.y * h, p[i].y - d.x * h};
    }
    if (a1) arc(left + n, p[n - 1], Vec2{-dn.y, dn.x}, dn, h1, cap.turn);
    if (a0) arc(left + 2 * n + a1, p[0], Vec2{d0.y, -d0.x}, Vec2{-d0.x, -d0.y}, h0, cap.turn);
}

}  // namespace vac::render
