// SPDX-License-Identifier: MIT
// Evaluation of a VAC at a time t (spec/evaluation.md, chapter 6): positions of vertices,
// sampled curves of edges and closed curves of faces, following the paper's Section 5: what
// renderers and importers need.
//
// An Evaluator is built once per layer (O(n log n)): it caches the id index, the time span of
// every cell, the tangent of every key vertex (6.5) and an interval index of time spans, so a
// query at one time costs in proportion to the cells alive at that time, not to the layer.
//
// Lifetime: an Evaluator keeps a reference to its layer, which must outlive it and must not
// change while it exists; it cannot be built from a temporary layer (that constructor is
// deleted). Thread-safety: every query is const and keeps no state between calls, so any
// number of threads may query one Evaluator at once; building and destroying it is not
// thread-safe with respect to queries on it.
//
// Errors: queries never throw for bad input (they may throw std::bad_alloc). A query on a
// cell that cannot be evaluated (invalid input only: a valid VAC always evaluates) returns an
// EvalStatus that says why.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

#include "vac/document.hpp"
#include "vac/query.hpp"

VAC_API_BEGIN
namespace vac {

/// The sampling rule of 6.4. The defaults are normative: changing them gives results that
/// differ from the golden slices. A plain value.
struct EvalOptions {
    double ds = 2.0;                 ///< target distance between samples (scene units)
    std::size_t maxSamples = 65536;  ///< cap on the samples of one interpolated curve
};

/// Kind of the closed curve an animated or key cycle yields at one time (6.10).
enum class CycleKind : std::uint8_t { Steiner, Simple, NonSimple };

/// One cycle of a face at time t: the cells it runs through (the slice's cycle) and its
/// closed polyline.
///
/// The closed-curve convention of the Evaluator, for edge curves and face cycles alike: a
/// closed curve ends where it starts, its last point a copy of its first (as key closed edges
/// store their curves, spec 3.3), so drawing it as an open polyline draws the whole loop.
/// A Steiner cycle has one point (its vertex). (The drawables of render.hpp are fill-ready
/// polygons and close implicitly instead; they say so.)
struct FaceCycle {
    CycleKind kind = CycleKind::NonSimple;  ///< what kind of closed curve
    std::vector<Halfedge> halfedges;        ///< edges alive at t (ids of the source cells)
    Id vertex = 0;                          ///< Steiner cycles: the vertex alive at t
    std::vector<Vec2> points;               ///< the closed polyline (see the convention above)
    /// Largest distance between consecutive pieces at their junctions, and between a vertex
    /// node and the edge ends beside it: 0 for a curve that closes (6.10.4). For animated
    /// cycles only junctions that touch an inbetween edge count (key edges meeting at a key
    /// vertex are the key-cell geometry checks' business); key cycles count every junction.
    double maxGap = 0.0;
};

/// Why an evaluation failed (invalid input only: a valid VAC always evaluates). Only the
/// names are stable; the numeric values may change between minor versions.
enum class EvalError : std::uint8_t {
    None,
    NotAlive,      ///< the cell does not exist at t
    BadReference,  ///< a reference does not resolve to a cell of the right kind
    BadTime,       ///< t1 >= t2, or times of a path or cycle disagree
    NoNodeAtTime,  ///< no node of an animated cycle exists at t (6.10.1)
    OpenOrbit,     ///< next_t does not return to the first node within the node count
    EmptyCycle,    ///< an animated cycle without nodes, or a cycle with nothing alive
    NonFinite,     ///< the result holds a number that is not finite (6.14.1: invalid input)
};
/// "none", "not-alive", "bad-reference", "bad-time", "no-node-at-time", "open-orbit",
/// "empty-cycle" or "non-finite".
const char* evalErrorName(EvalError e) noexcept;
/// What went wrong, as a phrase for messages ("none" for None).
const char* evalErrorMessage(EvalError e) noexcept;

/// The result of an evaluation query: ok(), or the EvalError that says why not (the
/// evaluation's diagnostic). On NonFinite the output holds the non-finite result; on any other
/// error it is unspecified. A plain value.
struct [[nodiscard]] EvalStatus {
    EvalError error = EvalError::None;                             ///< None when ok()
    bool ok() const noexcept { return error == EvalError::None; }  ///< No error.
    explicit operator bool() const noexcept { return ok(); }       ///< ok()
};

/// Evaluates one layer at any time (see the top of this header for lifetime and threads).
class Evaluator {
public:
    /// Builds the caches of `layer`. Never fails: an invalid layer gives failing queries.
    explicit Evaluator(const Layer& layer, EvalOptions options = {});
    /// Deleted: the evaluator would outlive the temporary layer it refers to.
    explicit Evaluator(const Layer&& layer, EvalOptions options = {}) = delete;
    ~Evaluator();
    Evaluator(const Evaluator&) = delete;
    Evaluator& operator=(const Evaluator&) = delete;

    const Layer& layer() const noexcept;          ///< The layer evaluated.
    const EvalOptions& options() const noexcept;  ///< The options given at construction.

    /// Time span (spec 4.2): a key cell's time, an inbetween cell's (before, after) times;
    /// empty when a reference it needs does not resolve or the handle names no cell. The same
    /// as vac::timeSpan() (query.hpp), cached.
    std::optional<TimeSpan> timeSpan(CellRef ref) const;
    /// Does the cell exist at t (spec 4.1)? The same as vac::existsAt(), cached.
    bool existsAt(CellRef ref, double t) const;
    /// Cells alive at t, in depth order: O(log n + k log k) for k cells alive.
    std::vector<CellRef> cellsAt(double t) const;
    /// Distinct times of the key cells, sorted.
    const std::vector<double>& keyTimes() const noexcept;

    /// Position of a key vertex (any t) or an inbetween vertex (t clamped to its span).
    EvalStatus vertexPosition(CellRef vertex, double t, Vec2& out) const;
    /// Sampled curve of an edge at t (6.8, 6.9), replacing `out`: a key edge's own curve; an
    /// inbetween edge's interpolated curve (t is clamped to its closed span [t1, t2]). A closed
    /// edge's curve repeats its first sample at the end (see FaceCycle for the conventions).
    EvalStatus edgeCurve(CellRef edge, double t, std::vector<Sample>& out) const;
    /// The cycles of a face at t (6.10, 6.11), replacing `out`: a key face's cycles, or the
    /// closed curves of an inbetween face's animated cycles at t (t must be inside its open
    /// span, else NotAlive).
    /// Each cycle's points follow the closed-curve convention (FaceCycle).
    EvalStatus faceCycles(CellRef face, double t, std::vector<FaceCycle>& out) const;

    /// Opaque: libvac's own engine behind this evaluator (its definition is not installed).
    struct Impl;
    const Impl& impl() const noexcept { return *impl_; }  ///< libvac's own use; opaque to programs.

private:
    std::unique_ptr<Impl> impl_;
};

}  // namespace vac
VAC_API_END
