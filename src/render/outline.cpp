// SPDX-License-Identifier: MIT
// Strokes are filled outlines: every sample is offset by half its width along the normal of
// the bisector of its two segments, as VPaint draws them (spec 6.15).
#include "render/outline.hpp"

#include <algorithm>
#include <cmath>

#if defined(__SSE2__) || defined(_M_X64)
#include <emmintrin.h>
#define VAC_OUTLINE_SSE2 1
#endif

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

// unit() of two vectors at once. Square root and division are correctly rounded in the
// packed form as in the scalar one, so the results are bit for bit those of unit(); the two
// lanes halve the time of the divider, which bounds the outline.
void unit2(double x0, double y0, double x1, double y1, Vec2& a, Vec2& b) {
#ifdef VAC_OUTLINE_SSE2
    const __m128d x = _mm_set_pd(x1, x0), y = _mm_set_pd(y1, y0);
    const __m128d q = _mm_add_pd(_mm_mul_pd(x, x), _mm_mul_pd(y, y));
    const __m128d inRange = _mm_and_pd(_mm_cmpgt_pd(q, _mm_set1_pd(1e-290)), _mm_cmplt_pd(q, _mm_set1_pd(1e290)));
    if (_mm_movemask_pd(inRange) == 3) {
        const __m128d r = _mm_div_pd(_mm_set1_pd(1.0), _mm_sqrt_pd(q));
        double ux[2], uy[2];
        _mm_storeu_pd(ux, _mm_mul_pd(x, r));
        _mm_storeu_pd(uy, _mm_mul_pd(y, r));
        a = Vec2{ux[0], uy[0]};
        b = Vec2{ux[1], uy[1]};
        return;
    }
#endif
    a = unit(x0, y0);
    b = unit(x1, y1);
}

double halfWidth(const Sample& s) { return std::max(0.0, std::isfinite(s.width) ? s.width : 0.0) / 2; }

// The bisector of two unit directions (the join), or one of them at a reversal or an open
// end, given the unit of their sum.
Vec2 bisectorOf(Vec2 sumUnit, Vec2 din, Vec2 dout) {
    if (sumUnit.x == 0 && sumUnit.y == 0) return (din.x != 0 || din.y != 0) ? din : dout;
    return sumUnit;
}

// The unit direction of every segment of p, into u[0 .. n-2].
void segmentDirections(const std::vector<Sample>& p, Vec2* u) {
    const std::size_t segments = p.size() - 1;
    std::size_t k = 0;
    for (; k + 1 < segments; k += 2)
        unit2(p[k + 1].x - p[k].x, p[k + 1].y - p[k].y, p[k + 2].x - p[k + 1].x, p[k + 2].y - p[k + 1].y, u[k],
              u[k + 1]);
    if (k < segments) u[k] = unit(p[k + 1].x - p[k].x, p[k + 1].y - p[k].y);
}

// The half circle of radius h around c from c + h·n to c − h·n through c + h·d, without its
// two ends: one point per entry of `turn` (cos, sin of the angles), written from `at`.
void arc(Vec2* at, const Sample& c, Vec2 n, Vec2 d, double h, const std::vector<Vec2>& turn) {
    for (const Vec2& cs : turn) *at++ = Vec2{c.x + h * (cs.x * n.x + cs.y * d.x), c.y + h * (cs.x * n.y + cs.y * d.y)};
}

// Both sides of the outline: sample i offset by its half width along the normal of the
// bisector of its segments, left[i] and right[-i]; d0 and dn are the bisectors at the ends.
// Sample i joins the segments i - 1 (in) and i (out): for a closed curve the one into sample 0
// comes from sample n - 2 (its last sample, a copy of the first, is left out); an open
// curve's ends have only one. The segment directions are first written where the left side
// goes (left[i] is read before it is overwritten), then the samples are taken two at a time.
void offsetSamples(const std::vector<Sample>& p, bool closed, Vec2* left, Vec2* right, Vec2& d0, Vec2& dn) {
    const std::size_t n = p.size(), m = closed ? n - 1 : n;
    segmentDirections(p, left);
    Vec2 previous = closed ? unit(p[0].x - p[n - 2].x, p[0].y - p[n - 2].y) : Vec2{0, 0};  // into sample i
    d0 = dn = Vec2{0, 0};
    auto place = [&](std::size_t i, Vec2 d) {
        if (i == 0) d0 = d;
        if (i + 1 == n) dn = d;
        double h = halfWidth(p[i]);
        left[i] = Vec2{p[i].x - d.y * h, p[i].y + d.x * h};
        *(right - i) = Vec2{p[i].x + d.y * h, p[i].y - d.x * h};
    };
    auto segment = [&](std::size_t i) { return i + 1 < n ? left[i] : Vec2{0, 0}; };  // out of sample i
    std::size_t i = 0;
    for (; i + 1 < m; i += 2) {
        const Vec2 in0 = previous, out0 = segment(i), out1 = segment(i + 1);
        Vec2 s0, s1;
        unit2(in0.x + out0.x, in0.y + out0.y, out0.x + out1.x, out0.y + out1.y, s0, s1);
        place(i, bisectorOf(s0, in0, out0));
        place(i + 1, bisectorOf(s1, out0, out1));
        previous = out1;
    }
    if (i < m) {
        const Vec2 out0 = segment(i);
        place(i, bisectorOf(unit(previous.x + out0.x, previous.y + out0.y), previous, out0));
    }
}

// A curve of one point is a dot: with capSegments, its disc as a polygon.
void dot(const Sample& c, int capSegments, StrokeShape& out) {
    double h = halfWidth(c);
    out.outline.resize(capSegments > 0 && h > 0 ? 1 : 0);
    if (out.outline.empty()) return;
    std::vector<Vec2>& ring = out.outline[0];
    ring.resize(2 * static_cast<std::size_t>(capSegments));
    for (int k = 0; k < 2 * capSegments; ++k) {
        double a = kPi * k / capSegments;
        ring[static_cast<std::size_t>(k)] = Vec2{c.x + h * std::cos(a), c.y + h * std::sin(a)};
    }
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
    if (n < 2) {
        dot(p[0], capSegments, out);
        return;
    }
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
    Vec2 d0, dn;  // the directions at the ends, for the caps
    offsetSamples(p, closed, left, right, d0, dn);
    if (a1) arc(left + n, p[n - 1], Vec2{-dn.y, dn.x}, dn, h1, cap.turn);
    if (a0) arc(left + 2 * n + a1, p[0], Vec2{d0.y, -d0.x}, Vec2{-d0.x, -d0.y}, h0, cap.turn);
}

}  // namespace vac::render
