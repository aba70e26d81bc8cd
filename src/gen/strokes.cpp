// SPDX-License-Identifier: MIT
// Animated strokes: a chain of m key open edges (m = 0 is a lone key vertex) at each full
// key time, joined to the next full key by inbetween vertices and inbetween open edges.
// Key times between two full keys key only some of the chain's vertices (local keyframes),
// so the animated vertices there hold several inbetween vertices (spec 3.7).
//
// Topology changes happen only between two consecutive full keys:
//   m 0 -> 1   an edge grows from a vertex (before path = that vertex); 1 -> 0 shrinks back;
//   m 1 -> 2   an appearing vertex cuts the edge (after path = two halfedges);
//   split      the middle vertex of a 2-chain becomes two vertices (two inbetween vertices
//              leave one key vertex); merge is the reverse.
#include <map>
#include <utility>

#include "gen/gen_internal.hpp"

namespace vac::gen {

namespace {

/// A cubic Bezier whose control points move at constant velocities.
struct StrokeShape {
    Vec2 p[4];
    Vec2 v[4];
    double width = 2.0;

    Vec2 at(double u, double tau) const {
        double a = 1.0 - u;
        double w[4] = {a * a * a, 3.0 * a * a * u, 3.0 * a * u * u, u * u * u};
        double x = 0.0, y = 0.0;
        for (int i = 0; i < 4; ++i) {
            x += w[i] * (p[i].x + v[i].x * tau);
            y += w[i] * (p[i].y + v[i].y * tau);
        }
        return {round3(x), round3(y)};
    }
    double widthAt(double u) const { return round3(width * (0.7 + 1.2 * u * (1.0 - u))); }
};

StrokeShape randomShape(Rng& rng) {
    StrokeShape s;
    Vec2 c{rng.range(0.0, kCanvasWidth), rng.range(0.0, kCanvasHeight)};
    double len = rng.range(40.0, 220.0);
    // Direction without trigonometry: a random vector, normalised (sqrt is exact).
    double dx = rng.range(-1.0, 1.0), dy = rng.range(-1.0, 1.0);
    double n = std::sqrt(dx * dx + dy * dy);
    if (n < 1e-3) dx = 1.0, dy = 0.0, n = 1.0;
    dx /= n;
    dy /= n;
    Vec2 drift{rng.range(-3.0, 3.0), rng.range(-3.0, 3.0)};
    for (int i = 0; i < 4; ++i) {
        double along = (i / 3.0 - 0.5) * len;
        double across = (i == 0 || i == 3) ? 0.0 : rng.range(-0.4, 0.4) * len;
        s.p[i] = {c.x + dx * along - dy * across, c.y + dy * along + dx * across};
        s.v[i] = {drift.x + rng.range(-1.0, 1.0), drift.y + rng.range(-1.0, 1.0)};
    }
    s.width = rng.range(1.0, 6.0);
    return s;
}

/// One key time of the stroke. Slots are edge ends: slot 2i = start of edge i, 2i+1 = its
/// end; joined chain vertices fill two slots with one id. m == 0 has a single slot.
struct StrokeKey {
    double time = 0.0;
    bool full = true;
    int m = 1;
    bool split = false;        ///< m == 2: the middle vertex is two vertices
    unsigned keyedGroups = 0;  ///< local keyframes: bit j = chain vertex j is keyed
    std::vector<Id> slot;
    std::vector<double> slotU;  ///< curve parameter of each slot's vertex
    std::vector<Halfedge> edges;
};

class StrokeBuilder {
public:
    StrokeBuilder(LayerBuilder& b, Rng& rng, std::uint32_t samples)
        : b_(b), rng_(rng), samples_(samples), shape_(randomShape(rng)), color_(randomColor(rng, 0.0, false)) {}

    void build(std::vector<StrokeKey>& keys);

private:
    LayerBuilder& b_;
    Rng& rng_;
    std::uint32_t samples_;
    StrokeShape shape_;
    Color color_;
    double t0_ = 0.0;
    std::map<std::pair<Id, Id>, Id> inbetweenVertices_;

    Id vertexAt(const StrokeKey& k, double u) { return b_.keyVertex(k.time, shape_.at(u, k.time - t0_), color_); }
    void makeVertices(StrokeKey& k);
    void makeEdges(StrokeKey& k);
    Id inbetweenVertex(Id before, Id after);
    AnimatedVertex chain(const std::vector<StrokeKey>& keys, std::size_t a, std::size_t b, std::size_t slot);
    void link(const std::vector<StrokeKey>& keys, std::size_t a, std::size_t b);
};

void StrokeBuilder::makeVertices(StrokeKey& k) {
    constexpr double kGap = 0.08;  // half the gap between the two vertices of a split
    if (k.m == 0) {
        k.slot.assign(1, vertexAt(k, 0.5));
        k.slotU.assign(1, 0.5);
        return;
    }
    k.slot.assign(2 * k.m, kNoId);
    k.slotU.assign(2 * k.m, 0.0);
    for (int j = 0; j <= k.m; ++j) {
        if (!k.full && !(k.keyedGroups & (1u << j))) continue;
        double u = static_cast<double>(j) / k.m;
        int left = 2 * (j - 1) + 1, right = 2 * j;  // slots meeting at chain vertex j
        if (j > 0 && j < k.m && k.split) {
            k.slotU[left] = u - kGap;
            k.slot[left] = vertexAt(k, u - kGap);
            k.slotU[right] = u + kGap;
            k.slot[right] = vertexAt(k, u + kGap);
            continue;
        }
        Id v = vertexAt(k, u);
        if (j > 0) k.slot[left] = v, k.slotU[left] = u;
        if (j < k.m) k.slot[right] = v, k.slotU[right] = u;
    }
}

void StrokeBuilder::makeEdges(StrokeKey& k) {
    for (int i = 0; i < k.m; ++i) {
        double u0 = k.slotU[2 * i], u1 = k.slotU[2 * i + 1];
        std::vector<Sample> curve(samples_);
        for (std::uint32_t s = 0; s < samples_; ++s) {
            double f = static_cast<double>(s) / (samples_ - 1);
            double u = u0 + (u1 - u0) * f;
            Vec2 p = shape_.at(s == 0 ? u0 : s + 1 == samples_ ? u1 : u, k.time - t0_);
            curve[s] = {p.x, p.y, shape_.widthAt(u)};
        }
        // Some edges are stored reversed and used as backward halfedges.
        bool reversed = rng_.chance(0.25);
        Id start = k.slot[2 * i], end = k.slot[2 * i + 1];
        if (reversed) {
            std::swap(start, end);
            for (std::size_t s = 0, e = curve.size() - 1; s < e; ++s, --e) std::swap(curve[s], curve[e]);
        }
        Id id = b_.keyOpenEdge(k.time, start, end, std::move(curve), color_);
        k.edges.push_back(Halfedge{id, !reversed});
    }
}

Id StrokeBuilder::inbetweenVertex(Id before, Id after) {
    auto key = std::make_pair(before, after);
    auto it = inbetweenVertices_.find(key);
    if (it != inbetweenVertices_.end()) return it->second;
    Id id = b_.inbetweenVertex(before, after, color_);
    inbetweenVertices_.emplace(key, id);
    return id;
}

/// The animated vertex of one slot from full key a to full key b, through the vertices the
/// local keyframes between them key.
AnimatedVertex StrokeBuilder::chain(const std::vector<StrokeKey>& keys, std::size_t a, std::size_t b,
                                    std::size_t slot) {
    AnimatedVertex av;
    Id prev = keys[a].slot[slot];
    for (std::size_t p = a + 1; p < b; ++p) {
        Id v = keys[p].slot[slot];
        if (v == kNoId) continue;
        av.vertices.push_back(inbetweenVertex(prev, v));
        prev = v;
    }
    av.vertices.push_back(inbetweenVertex(prev, keys[b].slot[slot]));
    return av;
}

void StrokeBuilder::link(const std::vector<StrokeKey>& keys, std::size_t a, std::size_t b) {
    const StrokeKey& ka = keys[a];
    const StrokeKey& kb = keys[b];
    auto one = [&](Id before, Id after) { return AnimatedVertex{{inbetweenVertex(before, after)}}; };
    if (ka.m == kb.m) {
        for (int i = 0; i < ka.m; ++i)
            b_.inbetweenOpenEdge(halfedgePath({ka.edges[i]}), halfedgePath({kb.edges[i]}), chain(keys, a, b, 2 * i),
                                 chain(keys, a, b, 2 * i + 1), color_);
    } else if (ka.m == 0 && kb.m == 1) {  // grows from a vertex
        b_.inbetweenOpenEdge(vertexPath(ka.slot[0]), halfedgePath({kb.edges[0]}), one(ka.slot[0], kb.slot[0]),
                             one(ka.slot[0], kb.slot[1]), color_);
    } else if (ka.m == 1 && kb.m == 0) {  // shrinks to a vertex
        b_.inbetweenOpenEdge(halfedgePath({ka.edges[0]}), vertexPath(kb.slot[0]), one(ka.slot[0], kb.slot[0]),
                             one(ka.slot[1], kb.slot[0]), color_);
    } else {  // 1 -> 2: cut by an appearing vertex
        b_.inbetweenOpenEdge(halfedgePath({ka.edges[0]}), halfedgePath({kb.edges[0], kb.edges[1]}),
                             one(ka.slot[0], kb.slot[0]), one(ka.slot[1], kb.slot[3]), color_);
    }
}

void StrokeBuilder::build(std::vector<StrokeKey>& keys) {
    t0_ = keys.front().time;
    for (StrokeKey& k : keys) {
        makeVertices(k);
        if (k.full) makeEdges(k);
    }
    std::size_t a = 0;
    for (std::size_t b = 1; b < keys.size(); ++b) {
        if (!keys[b].full) continue;
        link(keys, a, b);
        a = b;
    }
}

}  // namespace

void addStroke(LayerBuilder& builder, Rng& rng, const UnitPlan& plan, std::uint32_t samples, GenStats& stats) {
    const std::size_t n = plan.times.size();
    std::vector<StrokeKey> keys(n);
    std::vector<bool> mustBeFull(n, false);
    std::size_t c = n / 2 > 0 ? n / 2 : 1;  // where the event happens: between keys c-1 and c
    for (std::size_t k = 0; k < n; ++k) {
        keys[k].time = plan.times[k];
        if (!plan.hasEvent) continue;
        switch (plan.event) {
            case GenEvent::Grow:
                // Grows from a vertex; with four keys or more it also shrinks back to one.
                if (k == 0 || (n >= 4 && k + 1 == n)) keys[k].m = 0;
                break;
            case GenEvent::Cut: keys[k].m = k < c ? 1 : 2; break;
            case GenEvent::Split: keys[k].m = 2, keys[k].split = k >= c; break;
            case GenEvent::Merge: keys[k].m = 2, keys[k].split = k < c; break;
            default: break;
        }
    }
    for (std::size_t k = 1; k < n; ++k)
        if (keys[k].m != keys[k - 1].m || keys[k].split != keys[k - 1].split) mustBeFull[k] = mustBeFull[k - 1] = true;
    std::vector<bool> full = chooseFullKeys(rng, n, mustBeFull);
    for (std::size_t k = 0; k < n; ++k) {
        keys[k].full = full[k];
        if (full[k]) continue;
        unsigned groups = (1u << (keys[k].m + 1)) - 1u;
        keys[k].keyedGroups = 1u + rng.below(groups);  // a non-empty subset of the chain vertices
        ++stats.localKeys;
    }
    StrokeBuilder(builder, rng, samples).build(keys);
}

std::vector<bool> chooseFullKeys(Rng& rng, std::size_t keys, const std::vector<bool>& mustBeFull) {
    std::vector<bool> full(keys, false);
    for (std::size_t k = 0; k < keys; ++k) full[k] = k == 0 || k + 1 == keys || mustBeFull[k] || rng.chance(0.4);
    return full;
}

Color randomColor(Rng& rng, double minChannel, bool allowTranslucent) {
    Color c;
    c.r = std::floor(rng.range(minChannel, 255.999));
    c.g = std::floor(rng.range(minChannel, 255.999));
    c.b = std::floor(rng.range(minChannel, 255.999));
    c.a = allowTranslucent && rng.chance(0.25) ? 0.5 : 1.0;
    return c;
}

}  // namespace vac::gen
