// SPDX-License-Identifier: MIT
// The evaluation engine behind vac::Evaluator (vac/eval.hpp), with what only the validator
// and libvac's own slicing and rendering need: borrowed id indexes and key-edge magnitudes,
// switches for the time index and the caches, evaluation bounds, prepared cycles and
// junction walks. Internal: not installed, not exported.
#pragma once

#include <cmath>
#include <cstddef>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "vac/eval.hpp"
#include "vac/query.hpp"

namespace vac {

class EvalEngine;
namespace detail {
struct CycleIndex;   // per animated cycle: label index, resolved nodes, temporal chains
struct FixedEnds;    // the ends of an edge that do not depend on t
struct WalkScratch;  // the storage of animated-cycle walks, owned by the caller
void buildCycleIndex(const EvalEngine& ev, const AnimatedCycle& cycle, CycleIndex& out);
}  // namespace detail

/// EvalOptions plus the engine's cache switches.
struct EngineOptions : EvalOptions {
    EngineOptions() = default;
    EngineOptions(const EvalOptions& o) : EvalOptions(o) {}  // NOLINT: implicit on purpose
    /// Build the interval index and the key-time list. Without them (a one-pass user such as
    /// the validator) cellsAt() scans every cell and keyTimes() is empty.
    bool timeIndex = true;
    /// Cache every cell's time span, every edge's edgeBound() and every animated cycle's
    /// index at construction. Without (a one-pass user such as the validator, which asks about
    /// each cell once and prepares the cycles it walks, prepareCycle()) they are computed when
    /// asked, with the same results; with timeIndex also false only the tangents (6.5) and
    /// layerEdgeBound() are built.
    bool cellCache = true;
};

/// Magnitudes below this keep every operation of 6.4-6.10 finite (squares of coordinate
/// differences included), so a curve whose edgeBound() is below it needs no sampling to be
/// known finite.
inline constexpr double kSafeMagnitude = 1e150;

/// 2^1000: an inbetween vertex or edge whose evaluation bound (vertexBound(), edgeBound()) is
/// not below it is invalid (EVALUATION_OVERFLOW, spec 6.14.1); below it, every number its
/// evaluation computes is finite.
inline constexpr double kEvaluationLimit = 0x1p1000;

/// The largest |x|, |y| and width of a curve's samples, +inf when one is not finite (0 for
/// none): a key edge's edgeBound().
double curveMagnitude(const std::vector<Sample>& curve);

/// EvalEngine::keyCycle() without an engine, for the key cycles of a layer that is evaluated
/// at no other time (a slice): the polyline of a key cycle (6.3), reusing out's storage.
bool keyCycleOf(const Layer& layer, const IdIndex& index, const Cycle& cycle, FaceCycle& out,
                EvalError* error = nullptr);

/// The animated vertex (or key vertex) alive at t and its position.
struct VertexAt {
    Id cell = 0;
    Vec2 position;
};

class EvalEngine {
public:
    explicit EvalEngine(const Layer& layer, EngineOptions options = {});
    /// The same with an id index of the layer that the caller already has and, optionally,
    /// curveMagnitude() of every key edge in array order (both must outlive the evaluator;
    /// magnitudes of another size are ignored). What is given is not computed again.
    EvalEngine(const Layer& layer, const IdIndex& index, EngineOptions options = {},
               const std::vector<double>* keyEdgeMagnitudes = nullptr);
    EvalEngine(const Layer&&, EngineOptions = {}) = delete;
    EvalEngine(const Layer&&, const IdIndex&, EngineOptions = {}, const std::vector<double>* = nullptr) = delete;
    EvalEngine(const Layer&, const IdIndex&&, EngineOptions = {}, const std::vector<double>* = nullptr) = delete;
    ~EvalEngine();
    EvalEngine(const EvalEngine&) = delete;
    EvalEngine& operator=(const EvalEngine&) = delete;

    const Layer& layer() const { return layer_; }
    const IdIndex& index() const { return index_; }
    const EngineOptions& options() const { return options_; }

    /// Time span (spec 4.2): a key cell's time, an inbetween cell's cached span; empty when a
    /// reference it needs does not resolve.
    std::optional<TimeSpan> span(CellRef ref) const;
    bool aliveAt(CellRef ref, double t) const;
    /// Cells alive at t, in depth order: O(log n + k log k) for k cells alive.
    std::vector<CellRef> cellsAt(double t) const;
    /// Distinct times of the key cells, sorted.
    const std::vector<double>& keyTimes() const { return keyTimes_; }

    /// Tangent q(v) of a key vertex (6.5): mean slope to the key vertices joined to it by
    /// an inbetween vertex; zero when there are none.
    Vec2 tangent(CellRef keyVertex) const;

    /// Position of a key vertex (any t) or an inbetween vertex (t clamped to its span).
    std::optional<Vec2> vertexPosition(CellRef vertex, double t, EvalError* error = nullptr) const;
    /// The inbetween vertex of an animated vertex alive at t, or the key vertex between two
    /// of them when t is its time; t outside the span clamps to the first or last key vertex.
    std::optional<VertexAt> animatedVertexAt(const AnimatedVertex& av, double t, EvalError* error = nullptr) const;

    /// Sampled curve of an edge at t (6.8, 6.9): a key edge's own curve; an inbetween edge's
    /// interpolated curve (t is clamped to its closed span [t1, t2], which the validator uses
    /// to compare with the boundary). Closed curves repeat their first sample at the end.
    bool edgeCurve(CellRef edge, double t, std::vector<Sample>& out, EvalError* error = nullptr) const;

    /// The cycles of a face at t (6.10, 6.11): a key face's cycles, or the closed curves of
    /// an inbetween face's animated cycles at t (t must be inside its open span).
    bool faceCycles(CellRef face, double t, std::vector<FaceCycle>& out, EvalError* error = nullptr) const;
    /// One animated cycle at t. The walk works in `scratch` (cycle_index.hpp), which the
    /// caller owns and may reuse for any number of walks, one at a time.
    bool animatedCycleAt(const AnimatedCycle& cycle, double t, FaceCycle& out, detail::WalkScratch& scratch,
                         EvalError* error = nullptr) const;
    /// The same walk without geometry: kind, halfedges and Steiner vertex only (what the
    /// slice needs), no points and no gaps.
    bool animatedCycleCells(const AnimatedCycle& cycle, double t, FaceCycle& out, detail::WalkScratch& scratch,
                            EvalError* error = nullptr) const;
    /// One key cycle (6.3): its polyline, with the gaps between its halfedges.
    bool keyCycle(const Cycle& cycle, FaceCycle& out, EvalError* error = nullptr) const;

    /// A bound on |x|, |y| and width of every sample of edgeCurve(edge, t) at every t of the
    /// edge's closed span, found without sampling: a key edge's largest sample magnitude; for
    /// an inbetween edge, one derived from its sides and animated vertices. +inf when an input
    /// is not finite; nullopt when the edge is not proven evaluable at every t (unresolved or
    /// mistyped references, bad times): then only evaluating tells.
    std::optional<double> edgeBound(CellRef edge) const;
    /// A bound on |x| and |y| of vertexPosition(vertex, t) at every t (spec 6.14.1): a key
    /// vertex's largest coordinate; |p1| + |p2| + |dt m1| + |dt m2| for an inbetween vertex.
    /// +inf when an input (or the tangent, 6.5) is not finite; nullopt when the vertex cannot
    /// be evaluated (unresolved references, bad times).
    std::optional<double> vertexBound(CellRef vertex) const;
    /// At least edgeBound(e) for every edge e, key or inbetween, and vertexBound(v) for every
    /// vertex v, for which it is not empty,
    /// from the layer's largest magnitudes (positions, samples, tangents, inbetween-vertex
    /// durations) without resolving any edge; +inf when one of them is not finite.
    double layerEdgeBound() const { return layerEdgeBound_; }
    /// edgeBound(edge) exists and is below kSafeMagnitude: the curve is evaluable and finite
    /// at every t of its span. Without resolving curves when layerEdgeBound() is below it.
    bool provenFinite(CellRef edge) const;

    /// What a validator needs from an animated cycle at t (6.14): kind, halfedges and maxGap
    /// exactly as animatedCycleAt, but `points` holds only each piece's first point, except
    /// for pieces that edgeBound() cannot prove finite, which are sampled in full.
    bool animatedCycleJunctions(const AnimatedCycle& cycle, double t, FaceCycle& out, detail::WalkScratch& scratch,
                                EvalError* error = nullptr) const;
    /// Indexes an animated cycle once for walks at many times (labels, node cells and spans,
    /// which edge nodes edgeBound() proves finite); `out` is reused storage.
    void prepareCycle(const AnimatedCycle& cycle, detail::CycleIndex& out) const;
    /// animatedCycleJunctions() with a cycle prepared by prepareCycle(): the same result.
    bool animatedCycleJunctions(const AnimatedCycle& cycle, const detail::CycleIndex& prepared, double t,
                                FaceCycle& out, detail::WalkScratch& scratch, EvalError* error = nullptr) const;

    /// Number of samples N an inbetween edge gets (6.4), or 0 when it cannot be evaluated.
    std::size_t sampleCount(CellRef inbetweenEdge) const;

private:
    struct Interval {
        double first, last;
        std::uint32_t pos;  // depth position
    };
    const Layer& layer_;
    EngineOptions options_;
    IdIndex ownIndex_;  // empty when the caller's index is borrowed
    const IdIndex& index_;
    PerKind<std::vector<std::optional<TimeSpan>>> spans_;
    std::vector<Vec2> tangents_;
    std::vector<double> keyEdgeMagnitude_;                   // curveMagnitude() of each key edge (cached)
    const std::vector<double>* keyMagnitudes_ = nullptr;     // keyEdgeMagnitude_, the caller's, or none
    std::vector<std::optional<double>> inbetweenEdgeBound_;  // edgeBound() of each inbetween edge
    double layerEdgeBound_ = INFINITY;
    double keyMagnitude(std::uint32_t keyEdge) const;  // cached or computed
    std::optional<double> computeEdgeBound(const InbetweenEdge& e, bool curves = true) const;
    void build();
    void setSpan(CellKind kind, std::uint32_t index);
    void collectDepthOrder();
    double buildTangents();
    double boundOfLayer(double dtMax);
    void indexAnimatedCycles();
    void buildTimeIndex();
    std::vector<double> keyTimes_;
    std::vector<std::pair<double, std::uint32_t>> keyIndex_;  // (time, depth), sorted
    std::vector<Interval> intervals_;                         // sorted by first
    std::vector<double> maxLast_;                             // implicit tree augmentation
    std::vector<CellRef> byDepth_;

    // Animated cycles of the layer, indexed once so that one evaluation costs in proportion
    // to the nodes alive at t (plus a binary search), not to the cycle's whole history.
    std::vector<std::unique_ptr<detail::CycleIndex>> cycleIndex_;
    std::unordered_map<const AnimatedCycle*, std::size_t> cycleSlot_;
    enum class Walk : std::uint8_t { Cells, Junctions, Full };
    bool walkAnimatedCycle(const AnimatedCycle& cycle, double t, FaceCycle& out, detail::WalkScratch& scratch,
                           EvalError* error, Walk mode) const;
    bool walkIndexed(const AnimatedCycle& cycle, const detail::CycleIndex& ci, double t, FaceCycle& out,
                     detail::WalkScratch& scratch, EvalError* error, Walk mode) const;
    bool steinerAt(const detail::CycleIndex& ci, double t, const std::vector<long>& orbit, FaceCycle& out,
                   EvalError* error, bool geometry) const;
    bool piecesAt(const AnimatedCycle& cycle, const detail::CycleIndex& ci, double t, FaceCycle& out,
                  detail::WalkScratch& scratch, EvalError* error, Walk mode) const;
    bool exactEnds(CellRef edge, double t, Vec2& first, Vec2& last) const;
    bool fixedEnds(CellRef edge, detail::FixedEnds& out) const;
    std::optional<double> animatedVertexBound(const AnimatedVertex& av) const;
    bool closedStart(const Cycle& side, Sample& out, double& time) const;
    void buildIntervalTree(std::size_t lo, std::size_t hi);
    void stab(std::size_t lo, std::size_t hi, double t, std::vector<std::uint32_t>& out) const;
    friend struct EvalAccess;
    friend void detail::buildCycleIndex(const EvalEngine& ev, const AnimatedCycle& cycle, detail::CycleIndex& out);
};

/// The opaque implementation of vac::Evaluator: the engine with every cache on.
struct Evaluator::Impl {
    EvalEngine engine;
    Impl(const Layer& layer, const EvalOptions& options) : engine(layer, options) {}
};

}  // namespace vac
