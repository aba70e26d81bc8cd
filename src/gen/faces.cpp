// SPDX-License-Identifier: MIT
// Animated faces: every key time keys the face's boundaries (an outer boundary, and a hole
// for the Hole event) as key closed edges, or as key vertices while a boundary is a point;
// consecutive keys of a boundary are joined by an inbetween closed edge (or, point to point,
// an inbetween vertex). Full keys also have a key face; between two full keys one inbetween
// face whose animated cycles (spec 3.8) run, per boundary, through the boundary's inbetween
// cells and the key cells of the key times in between (local keyframes):
//   inbetween, key, inbetween, ..., inbetween  (before/after links chain them in time; every
//   node is its own previous and next: a simple cycle or a Steiner vertex at every time).
// Events: Hole = the hole is a Steiner point that grows into a closed edge, and with four
// keys or more shrinks back to a point at the last key; Shrink = the outer closed edge
// shrinks to a point at the last key.
#include <utility>

#include "gen/gen_internal.hpp"

namespace vac::gen {

namespace {

struct FaceShape {
    Vec2 centre, velocity, holeOffset;
    double radius = 50.0, growth = 0.0, width = 1.5;
    std::vector<double> wobble;  ///< per sample, relative radius change

    double radiusAt(double tau) const {
        double r = radius + growth * tau;
        return r < 8.0 ? 8.0 : r;
    }
    Vec2 centreAt(double tau) const {
        return {round3(centre.x + velocity.x * tau), round3(centre.y + velocity.y * tau)};
    }
    Vec2 holeAt(double tau) const {
        Vec2 c = centreAt(tau);
        double s = radiusAt(tau) / radius;
        return {round3(c.x + holeOffset.x * s), round3(c.y + holeOffset.y * s)};
    }
    /// A closed curve of n = wobble.size() + 1 samples (the first repeated at the end).
    std::vector<Sample> ring(double tau, bool hole) const;
};

/// Point j of q on the unit circle, without trigonometry (rational parametrisation, two halves).
Vec2 circlePoint(std::size_t j, std::size_t q) {
    double a = static_cast<double>(j) / static_cast<double>(q);
    bool second = a >= 0.5;
    double s = 4.0 * (second ? a - 0.5 : a) - 1.0;
    double d = 1.0 + s * s;
    Vec2 p{(1.0 - s * s) / d, 2.0 * s / d};
    return second ? Vec2{-p.x, -p.y} : p;
}

std::vector<Sample> FaceShape::ring(double tau, bool hole) const {
    const std::size_t q = wobble.size();
    Vec2 c = hole ? holeAt(tau) : centreAt(tau);
    double r = radiusAt(tau) * (hole ? 0.3 : 1.0);
    std::vector<Sample> out(q + 1);
    for (std::size_t j = 0; j < q; ++j) {
        Vec2 u = circlePoint(j, q);
        double rj = r * (1.0 + wobble[j]);
        out[j] = {round3(c.x + rj * u.x), round3(c.y + rj * u.y), round3(width)};
    }
    out[q] = out[0];
    return out;
}

FaceShape randomFaceShape(Rng& rng, std::uint32_t samples) {
    FaceShape f;
    f.centre = {rng.range(0.0, kCanvasWidth), rng.range(0.0, kCanvasHeight)};
    f.velocity = {rng.range(-2.0, 2.0), rng.range(-2.0, 2.0)};
    f.radius = rng.range(25.0, 130.0);
    f.growth = rng.range(-0.6, 0.6);
    f.holeOffset = {rng.range(-0.25, 0.25) * f.radius, rng.range(-0.25, 0.25) * f.radius};
    f.width = rng.range(0.5, 3.0);
    std::size_t q = samples < 4 ? 3 : samples - 1;
    f.wobble.resize(q);
    for (double& w : f.wobble) w = rng.range(-0.12, 0.12);
    return f;
}

/// One boundary (outer or hole) at one key time that keys it.
struct BoundaryKey {
    std::size_t key = 0;
    Id cell = 0;
    bool loop = true;  ///< key closed edge; false = key vertex (a point)
};

Cycle keyCycle(const BoundaryKey& k) { return k.loop ? halfedgeCycle({forward(k.cell)}) : steinerCycle(k.cell); }

/// What the steps of addFace() share: the face's boundaries (outer, and the hole of the Hole
/// event) and which of them is a closed edge (a loop) or a point at each key.
struct FacePlan {
    const UnitPlan& unit;
    std::size_t keys = 0;        ///< key times of the unit
    std::size_t boundaries = 1;  ///< 2 with a hole
    bool hole = false, shrink = false;
    std::size_t holeFrom = 1, holeTo = 1;  ///< the hole is a closed edge at keys [holeFrom, holeTo)

    explicit FacePlan(const UnitPlan& p) : unit(p), keys(p.times.size()) {
        hole = p.hasEvent && p.event == GenEvent::Hole;
        shrink = p.hasEvent && p.event == GenEvent::Shrink;
        boundaries = hole ? 2 : 1;
        holeFrom = keys / 2 > 0 ? keys / 2 : 1;
        holeTo = keys >= 4 ? keys - 1 : keys;  // from here on the hole is a point again
    }
    bool isLoop(std::size_t b, std::size_t k) const {
        if (b == 0) return !(shrink && k + 1 == keys);
        return k >= holeFrom && k < holeTo;
    }
};

/// Per boundary, its key cells in time order. A full key keys every boundary; a local
/// keyframe only some of them (the random draws come in the same order as the cells).
std::vector<std::vector<BoundaryKey>> keyBoundaries(LayerBuilder& builder, Rng& rng, const FacePlan& fp,
                                                    const FaceShape& shape, const std::vector<bool>& full,
                                                    GenStats& stats) {
    const double t0 = fp.unit.times.front();
    std::vector<std::vector<BoundaryKey>> keyed(fp.boundaries);
    for (std::size_t k = 0; k < fp.keys; ++k) {
        unsigned mask = (1u << fp.boundaries) - 1u;
        if (!full[k]) {
            mask = 1u + rng.below(mask);                  // a local keyframe keys some of the boundaries
            if (fp.hole && k == fp.holeFrom) mask |= 2u;  // so that the hole does become a closed edge
            ++stats.localKeys;
        }
        double t = fp.unit.times[k], tau = t - t0;
        for (std::size_t b = 0; b < fp.boundaries; ++b) {
            if (!(mask & (1u << b))) continue;
            BoundaryKey bk{k, 0, fp.isLoop(b, k)};
            if (bk.loop) bk.cell = builder.keyClosedEdge(t, shape.ring(tau, b == 1));
            else bk.cell = builder.keyVertex(t, b == 1 ? shape.holeAt(tau) : shape.centreAt(tau));
            keyed[b].push_back(bk);
        }
    }
    return keyed;
}

/// Inbetween cells between consecutive keys of each boundary: result[b][i] joins keyed[b][i]
/// and keyed[b][i + 1] (an inbetween vertex from point to point, else a closed edge).
std::vector<std::vector<Id>> joinBoundaryKeys(LayerBuilder& builder, Rng& rng,
                                              const std::vector<std::vector<BoundaryKey>>& keyed) {
    std::vector<std::vector<Id>> inbetweens(keyed.size());
    for (std::size_t b = 0; b < keyed.size(); ++b) {
        for (std::size_t i = 0; i + 1 < keyed[b].size(); ++i) {
            const BoundaryKey& x = keyed[b][i];
            const BoundaryKey& y = keyed[b][i + 1];
            if (!x.loop && !y.loop) {
                inbetweens[b].push_back(builder.inbetweenVertex(x.cell, y.cell));
                continue;
            }
            Cycle after = keyCycle(y);
            if (y.loop && rng.chance(0.2)) after.s0 = round3(rng.unit() * 0.999);
            inbetweens[b].push_back(builder.inbetweenClosedEdge(keyCycle(x), std::move(after)));
        }
    }
    return inbetweens;
}

/// The animated cycle of one boundary between its entries ia and ib (two full keys): its
/// inbetween cells and the key cells of the local keyframes between them, chained in time.
AnimatedCycle boundaryCycle(const std::vector<BoundaryKey>& keyed, const std::vector<Id>& inbetweens, std::size_t ia,
                            std::size_t ib) {
    AnimatedCycle cycle;
    std::vector<AnimatedCycleNode>& nodes = cycle.nodes;
    auto add = [&](Id cell, bool edge) {
        AnimatedCycleNode node;
        node.label = static_cast<NodeLabel>(nodes.size() + 1);
        node.cell = cell;
        node.orientation = edge ? Orientation::Forward : Orientation::None;
        node.previous = node.next = node.label;
        if (!nodes.empty()) {
            node.before = nodes.back().label;
            nodes.back().after = node.label;
        }
        nodes.push_back(node);
    };
    for (std::size_t i = ia; i < ib; ++i) {
        if (i > ia) add(keyed[i].cell, keyed[i].loop);
        add(inbetweens[i], keyed[i].loop || keyed[i + 1].loop);
    }
    return cycle;
}

}  // namespace

void addFace(LayerBuilder& builder, Rng& rng, const UnitPlan& plan, std::uint32_t samples, GenStats& stats) {
    const FacePlan fp(plan);
    const FaceShape shape = randomFaceShape(rng, samples);
    const Color fill = randomColor(rng, 60.0, true);
    std::vector<bool> full = chooseFullKeys(rng, fp.keys, std::vector<bool>(fp.keys, false));
    const auto keyed = keyBoundaries(builder, rng, fp, shape, full, stats);
    const auto inbetweens = joinBoundaryKeys(builder, rng, keyed);

    // Key faces at full keys; index of each boundary's entry at each full key.
    std::vector<Id> keyFaces(fp.keys, kNoId);
    std::vector<std::vector<std::size_t>> entryAt(fp.boundaries, std::vector<std::size_t>(fp.keys, 0));
    for (std::size_t b = 0; b < fp.boundaries; ++b)
        for (std::size_t i = 0; i < keyed[b].size(); ++i) entryAt[b][keyed[b][i].key] = i;
    for (std::size_t k = 0; k < fp.keys; ++k) {
        if (!full[k]) continue;
        std::vector<Cycle> cycles;
        for (std::size_t b = 0; b < fp.boundaries; ++b) cycles.push_back(keyCycle(keyed[b][entryAt[b][k]]));
        keyFaces[k] = builder.keyFace(plan.times[k], std::move(cycles), fill);
    }

    // Inbetween faces between consecutive full keys.
    std::size_t fa = 0;
    for (std::size_t fb = 1; fb < fp.keys; ++fb) {
        if (!full[fb]) continue;
        std::vector<AnimatedCycle> cycles;
        for (std::size_t b = 0; b < fp.boundaries; ++b)
            cycles.push_back(boundaryCycle(keyed[b], inbetweens[b], entryAt[b][fa], entryAt[b][fb]));
        builder.inbetweenFace({keyFaces[fa]}, {keyFaces[fb]}, std::move(cycles), fill);
        fa = fb;
    }
}

}  // namespace vac::gen
