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

Vec2 unit(double x, double y) {
    double l = std::hypot(x, y);
    return l > 0 ? Vec2{x / l, y / l} : Vec2{0, 0};
}

double halfWidth(const Sample& s) { return std::max(0.0, std::isfinite(s.width) ? s.width : 0.0) / 2; }

// Direction of the bisector at sample i (the join), or of the one segment at an open end.
Vec2 direction(const std::vector<Sample>& p, bool closed, std::size_t i) {
    std::size_t n = p.size();
    Vec2 din{0, 0}, dout{0, 0};
    if (i > 0) din = unit(p[i].x - p[i - 1].x, p[i].y - p[i - 1].y);
    else if (closed && n > 2) din = unit(p[0].x - p[n - 2].x, p[0].y - p[n - 2].y);
    if (i + 1 < n) dout = unit(p[i + 1].x - p[i].x, p[i + 1].y - p[i].y);
    else if (closed && n > 2) dout = unit(p[1].x - p[0].x, p[1].y - p[0].y);
    Vec2 d = unit(din.x + dout.x, din.y + dout.y);
    if (d.x == 0 && d.y == 0) d = (din.x != 0 || din.y != 0) ? din : dout;  // a reversal
    return d;
}

// The half circle of radius h around c from c + h·n to c − h·n through c + h·d, without its
// two ends.
void arc(std::vector<Vec2>& ring, const Sample& c, Vec2 n, Vec2 d, double h, int segments) {
    if (!(h > 0)) return;
    for (int k = 1; k < segments; ++k) {
        double a = kPi * k / segments;
        double cs = std::cos(a), sn = std::sin(a);
        ring.push_back(Vec2{c.x + h * (cs * n.x + sn * d.x), c.y + h * (cs * n.y + sn * d.y)});
    }
}

}  // namespace

void strokeOutline(const std::vector<Sample>& curve, bool closedEdge, int capSegments, StrokeShape& out) {
    out.outline.clear();
    out.caps.clear();
    capSegments = std::clamp(capSegments, 0, 256);
    std::vector<Sample> p;
    distinct(curve, p);
    if (p.empty()) return;
    std::size_t n = p.size();
    bool closed = closedEdge && n > 2;
    if (!closed) {  // round caps; a single point is a dot
        out.caps.push_back(Disc{{p.front().x, p.front().y}, halfWidth(p.front())});
        if (n >= 2) out.caps.push_back(Disc{{p.back().x, p.back().y}, halfWidth(p.back())});
    }
    if (n < 2) {  // a dot: with capSegments, its disc as a polygon
        double h = halfWidth(p[0]);
        if (capSegments > 0 && h > 0) {
            std::vector<Vec2> ring;
            for (int k = 0; k < 2 * capSegments; ++k) {
                double a = kPi * k / capSegments;
                ring.push_back(Vec2{p[0].x + h * std::cos(a), p[0].y + h * std::sin(a)});
            }
            out.outline.push_back(std::move(ring));
        }
        return;
    }
    std::vector<Vec2> left(n), right(n), dirs(n);
    for (std::size_t i = 0; i < n; ++i) {
        Vec2 d = direction(p, closed, i);
        double h = halfWidth(p[i]);
        dirs[i] = d;
        left[i] = Vec2{p[i].x - d.y * h, p[i].y + d.x * h};
        right[i] = Vec2{p[i].x + d.y * h, p[i].y - d.x * h};
    }
    if (closed) {
        left.pop_back();
        right.pop_back();
        std::reverse(right.begin(), right.end());
        out.outline.push_back(std::move(left));
        out.outline.push_back(std::move(right));
        return;
    }
    std::vector<Vec2> ring;
    ring.reserve(2 * n + (capSegments > 0 ? 2 * static_cast<std::size_t>(capSegments) : 0));
    ring.insert(ring.end(), left.begin(), left.end());
    if (capSegments > 0) {
        Vec2 d = dirs[n - 1];
        arc(ring, p[n - 1], Vec2{-d.y, d.x}, d, halfWidth(p[n - 1]), capSegments);
    }
    ring.insert(ring.end(), right.rbegin(), right.rend());
    if (capSegments > 0) {
        Vec2 d = dirs[0];
        arc(ring, p[0], Vec2{d.y, -d.x}, Vec2{-d.x, -d.y}, halfWidth(p[0]), capSegments);
    }
    out.outline.push_back(std::move(ring));
}

}  // namespace vac::render
