// SPDX-License-Identifier: MIT
#include "vpaint/vec_curves.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace vac::detail {

namespace {

// VPaint measures distances as the norm of the difference; so do we, never std::hypot, so
// that both sides of a threshold agree to the last bit.
double dist(const Sample& a, const Sample& b) {
    double dx = a.x - b.x, dy = a.y - b.y;
    return std::sqrt(dx * dx + dy * dy);
}

Sample lerp(const Sample& a, const Sample& b, double u) {
    return Sample{a.x + u * (b.x - a.x), a.y + u * (b.y - a.y), a.width + u * (b.width - a.width)};
}

// Distance from p to the segment ab.
double toSegment(const Sample& p, const Sample& a, const Sample& b) {
    double vx = b.x - a.x, vy = b.y - a.y;
    double len2 = vx * vx + vy * vy;
    double u = len2 > 0 ? ((p.x - a.x) * vx + (p.y - a.y) * vy) / len2 : 0.0;
    u = std::max(0.0, std::min(1.0, u));
    Sample q = lerp(a, b, u);
    return dist(p, q);
}

bool near(double a, double b) { return std::fabs(a - b) <= 1e-5 * std::max(1.0, std::fabs(a)); }

// VPaint's cleaning: drops samples too close to the previous one kept (1.6's larger epsilon
// for curves of at most four samples, so that the curve survives both 1.6 and 1.7).
std::vector<Sample> clean(const std::vector<Sample>& c) {
    if (c.size() < 3) return c;
    const bool few = c.size() <= 4;
    const double eps = 0.5;
    const double inner = few ? eps / 2 : kVecStep / 2;
    const double last = few ? eps / 2 : kVecStep / 4;
    std::vector<Sample> k{c.front()};
    for (std::size_t i = 1; i + 1 < c.size(); ++i)
        if (!(dist(c[i], k.back()) < inner)) k.push_back(c[i]);
    k.push_back(c.back());
    if (k.size() >= 3 && dist(k[k.size() - 2], k.back()) < last) k.erase(k.end() - 2);
    return k;
}

// VPaint's subdivision: a midpoint by the four-point scheme on every segment longer than the
// step, until none is. The caller only needs to know whether it would do anything.
bool wouldSubdivide(const std::vector<Sample>& c) {
    for (std::size_t i = 1; i < c.size(); ++i)
        if (dist(c[i - 1], c[i]) > kVecStep) return true;
    return false;
}

}  // namespace

bool vpaintKeeps(const std::vector<Sample>& c, bool closed) {
    if (c.size() < 2) return false;  // VPaint replaces empty and one-sample curves
    if (c.size() <= 4)
        for (std::size_t i = 1; i < c.size(); ++i)
            if (dist(c[i - 1], c[i]) < 0.5) return false;  // 1.6 pushes such samples apart
    std::vector<Sample> k = clean(c);
    if (k.size() == c.size()) return !wouldSubdivide(k);
    // Cleaning removed samples: VPaint's own files still come back the same when the
    // subdivision re-creates each removed sample where it was (the four-point midpoint).
    std::vector<Sample> s = k;
    // Each pass only adds samples: once there are more than c has, c is not a fixed point.
    for (int pass = 0; pass < 64 && s.size() <= c.size() && wouldSubdivide(s); ++pass) {
        std::vector<Sample> t{s.front()};
        const std::size_t n = s.size();
        for (std::size_t i = 1; i < n; ++i) {
            const Sample& p1 = s[i - 1];
            const Sample& p2 = s[i];
            if (dist(p1, p2) > kVecStep) {
                const Sample& p0 = i >= 2 ? s[i - 2] : (closed && n > 2 ? s[n - 2] : p1);
                const Sample& p3 = i + 1 < n ? s[i + 1] : (closed && n > 2 ? s[1] : p2);
                auto f = [](double a0, double a1, double a2, double a3) {
                    return 9.0 / 16.0 * (a1 + a2) - 1.0 / 16.0 * (a0 + a3);
                };
                t.push_back(Sample{f(p0.x, p1.x, p2.x, p3.x), f(p0.y, p1.y, p2.y, p3.y),
                                   f(p0.width, p1.width, p2.width, p3.width)});
            }
            t.push_back(p2);
        }
        s = std::move(t);
    }
    if (s.size() != c.size()) return false;
    for (std::size_t i = 0; i < c.size(); ++i)
        if (!near(s[i].x, c[i].x) || !near(s[i].y, c[i].y) || !near(s[i].width, c[i].width)) return false;
    return true;
}

StableCurve makeVpaintStable(const std::vector<Sample>& c, bool closed) {
    StableCurve r;
    if (c.size() < 2 || vpaintKeeps(c, closed)) {
        r.samples = c;
        return r;
    }
    constexpr double lo = kVecStep / 2, hi = kVecStep, lastLo = kVecStep / 4;
    std::vector<Sample>& out = r.samples;
    std::vector<std::size_t> from;  // index in c of each sample of out taken from c
    out.push_back(c.front());
    from.push_back(0);
    // A segment ab longer than the step becomes m = ceil(L / step) equal pieces: each is
    // longer than step / 2 and at most the step.
    auto reach = [&](const Sample& b) {
        const Sample a = out.back();
        double len = dist(a, b);
        if (len > hi && std::isfinite(len)) {
            auto m = static_cast<std::size_t>(std::ceil(len / hi));
            for (std::size_t j = 1; j < m; ++j)
                out.push_back(lerp(a, b, static_cast<double>(j) / static_cast<double>(m)));
            from.resize(out.size(), SIZE_MAX);
            r.split = true;
        }
        out.push_back(b);
    };
    for (std::size_t i = 1; i + 1 < c.size(); ++i) {
        if (dist(c[i], out.back()) < lo) continue;  // VPaint would drop it
        reach(c[i]);
        from.push_back(i);
    }
    // The last sample stays; the one before it must be at least a quarter step away.
    while (out.size() >= 2 && dist(out.back(), c.back()) < lastLo) {
        out.pop_back();
        from.pop_back();
    }
    reach(c.back());
    from.push_back(c.size() - 1);
    // How far the removed samples are from what is written: a removed sample lies within
    // half a step after the kept sample before it, so its distance to the segment that starts
    // there bounds how far it moved.
    std::vector<std::size_t> keptAt;  // positions in out of the samples taken from c
    for (std::size_t p = 0; p < out.size(); ++p)
        if (from[p] != SIZE_MAX) keptAt.push_back(p);
    std::size_t q = 0;  // keptAt[q]: the last sample taken from c at or before i
    for (std::size_t i = 0; i < c.size(); ++i) {
        while (q + 1 < keptAt.size() && from[keptAt[q + 1]] <= i) ++q;
        const std::size_t k = keptAt[q];
        if (from[k] == i) continue;
        r.thinned = true;
        r.moved = std::max(r.moved, k + 1 < out.size() ? toSegment(c[i], out[k], out[k + 1]) : dist(c[i], out[k]));
    }
    return r;
}

}  // namespace vac::detail
