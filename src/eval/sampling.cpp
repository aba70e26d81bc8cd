// SPDX-License-Identifier: MIT
#include "eval/sampling.hpp"

#include <algorithm>
#include <cmath>

namespace vac::detail {

void buildChain(const std::vector<Piece>& pieces, Chain& out) {
    out.points.clear();
    out.acc.clear();
    std::size_t total = 0;
    for (const Piece& p : pieces) total += p.curve ? p.curve->size() : 0;
    out.points.reserve(total);
    out.acc.reserve(total);
    double s = 0.0;
    for (const Piece& p : pieces) {
        if (!p.curve || p.curve->empty()) continue;
        const auto& c = *p.curve;
        std::size_t n = c.size();
        for (std::size_t k = 0; k < n; ++k) {
            const Sample& q = p.forward ? c[k] : c[n - 1 - k];
            if (k > 0) {
                const Sample& prev = out.points.back();
                double dx = q.x - prev.x, dy = q.y - prev.y;
                s += std::sqrt(dx * dx + dy * dy);
            }
            out.points.push_back(q);
            out.acc.push_back(s);
        }
    }
}

Sample pointAt(const Chain& chain, double s) {
    const auto& acc = chain.acc;
    if (acc.empty()) return Sample{};
    if (!(s > 0.0)) return chain.points.front();
    if (s >= acc.back()) return chain.points.back();
    // First index whose arclength is >= s; the segment ending there has non-zero length
    // because acc[k - 1] < s <= acc[k].
    std::size_t k = static_cast<std::size_t>(std::lower_bound(acc.begin(), acc.end(), s) - acc.begin());
    if (k == 0) return chain.points.front();
    const Sample& a = chain.points[k - 1];
    const Sample& b = chain.points[k];
    double len = acc[k] - acc[k - 1];
    double f = len > 0.0 ? (s - acc[k - 1]) / len : 0.0;
    return Sample{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.width + f * (b.width - a.width)};
}

void sampleOpen(const Chain& chain, std::size_t n, std::vector<Sample>& out) {
    out.resize(n);
    if (n == 0 || chain.points.empty()) return;
    double len = chain.length();
    for (std::size_t i = 0; i < n; ++i)
        out[i] = pointAt(chain, len * (static_cast<double>(i) / static_cast<double>(n - 1)));
    out.front() = chain.points.front();
    out.back() = chain.points.back();
}

Sample closedSample(const Chain& chain, double s0, std::size_t i, std::size_t n) {
    if (!std::isfinite(s0)) s0 = 0.0;
    double u = s0 + static_cast<double>(i) / static_cast<double>(n - 1);
    u -= std::floor(u);
    return pointAt(chain, chain.length() * u);
}

void sampleClosed(const Chain& chain, double s0, std::size_t n, std::vector<Sample>& out) {
    out.resize(n);
    if (n == 0 || chain.points.empty()) return;
    for (std::size_t i = 0; i + 1 < n; ++i) out[i] = closedSample(chain, s0, i, n);
    out.back() = out.front();
}

std::size_t sampleCountFor(double lMax, double ds, std::size_t nMin, std::size_t maxSamples) {
    std::size_t cap = std::max(maxSamples, nMin);
    if (!(ds > 0.0) || !std::isfinite(lMax)) return cap;
    double q = std::floor(lMax / ds) + 2.0;
    if (!(q < static_cast<double>(cap))) return cap;
    return std::max(nMin, static_cast<std::size_t>(q));
}

}  // namespace vac::detail
