// SPDX-License-Identifier: MIT
// Building a VAC from keyframed drawings, the way drawing and animation tools hold them
// (spec/authoring.md, chapter 13): key drawings at key times, each a set of strokes and filled
// regions with a stable identity across keys. The builder makes the key cells of every key
// drawing and, between consecutive keys, the inbetween cells that move what exists in both,
// plus the paper's topological events where the identities do not match: a stroke that
// appears grows from a vertex, one that disappears shrinks to one, a hole that appears grows
// from a point, regions that split or merge as the input says (13.3).
//
// Errors: input the builder cannot turn into a valid VAC (non-finite numbers, a region bounded
// by a stroke that is not closed, unknown `from` ids, ...) is rejected with one
// AnimationError per problem (key index, time, item id, what is wrong); the result then has
// no cells. A successful result validates with zero errors (vac::validate()); the builder
// checks that before returning (AnimationOptions::validate).
//
// Thread-safety: the functions are pure; they share no state. Lifetimes: results own
// everything they hold.
//
// For code that builds cells directly with vac::LayerBuilder, this header also gives depth
// placement (moveToFront, moveToBack, moveAbove) and animated-cycle helpers (timeChainCycle,
// ringCycle).
#pragma once

#include <cstddef>
#include <string>
#include <unordered_map>
#include <vector>

#include "vac/diagnostics.hpp"
#include "vac/document.hpp"

VAC_API_BEGIN
namespace vac {

/// One stroke of a key drawing (13.2).
struct KeyStroke {
    /// Identity across key drawings: unique among the strokes and regions of one drawing,
    /// not empty.
    std::string id;
    /// Centre line: at least 2 points for an open stroke, at least 3 distinct points for a
    /// closed one (whose last point may repeat the first; it is added when it does not).
    /// Coordinates finite, widths finite and >= 0 (full stroke width).
    std::vector<Sample> points;
    bool closed = false;  ///< a closed stroke (a loop)
    Color color;          ///< r, g, b in [0, 255], a in [0, 1]
    /// The strokes of the previous key drawing this stroke continues (13.3). Empty: the
    /// stroke of the same id there, if any. Several ids: they merge into this stroke; one id
    /// named by several strokes: it splits. Only strokes of the same kind (open, closed).
    std::vector<std::string> from;
};

/// One filled region of a key drawing (13.2): the area enclosed by closed strokes of the
/// same drawing (its outer boundary and its holes) under a winding rule.
struct KeyRegion {
    std::string id;  ///< as KeyStroke::id
    /// Ids of closed strokes of the same drawing, each at most once, at least one.
    std::vector<std::string> boundary;
    Color color;                                 ///< fill colour
    WindingRule winding = WindingRule::EvenOdd;  ///< winding rule of its boundary
    /// The regions of the previous key drawing this region continues (13.3), as
    /// KeyStroke::from: empty means the region of the same id there, if any.
    std::vector<std::string> from;
};

/// Everything drawn at one key time.
struct KeyDrawing {
    double time = 0.0;               ///< finite; key drawings are given in strictly increasing time
    std::vector<KeyStroke> strokes;  ///< its strokes
    std::vector<KeyRegion> regions;  ///< its filled regions
    /// Depth order of the drawing, back to front: every stroke and region id exactly once.
    /// Empty: the regions (in their order) behind the strokes (in theirs).
    std::vector<std::string> order;
};

/// Where the input is wrong.
struct AnimationError {
    std::size_t key = 0;  ///< index of the key drawing
    double time = 0.0;    ///< its time
    std::string id;       ///< the stroke or region (empty: the drawing itself)
    std::string message;  ///< what is wrong
};

/// How buildAnimation() works.
struct AnimationOptions {
    /// Run vac::validate() on the result and report any error it finds as an AnimationError
    /// (the result then has no cells). Only turn off when the input is known to be right.
    bool validate = true;
};

/// The result of buildAnimation(): ok(), or one AnimationError per problem (its diagnostics).
/// A plain value.
struct [[nodiscard]] AnimationResult {
    Layer layer;                         ///< the VAC; no cells when errors is not empty
    std::vector<AnimationError> errors;  ///< one per problem; empty when ok()
    /// keyCells[k][id]: the key edge or key face that item `id` of key drawing k became.
    std::vector<std::unordered_map<std::string, Id>> keyCells;
    bool ok() const noexcept { return errors.empty(); }       ///< No error.
    explicit operator bool() const noexcept { return ok(); }  ///< ok()
};

/// Builds one layer from key drawings (13.3). Zero drawings give an empty layer.
AnimationResult buildAnimation(const std::vector<KeyDrawing>& keys, const AnimationOptions& options = {});

/// One line per error, "key K (t=T) ID: message".
std::string formatAnimationErrors(const std::vector<AnimationError>& errors);

// --- For LayerBuilder users --------------------------------------------------------------

/// The result of an edit of a layer: ok(), or one Error diagnostic per id that names no cell
/// of the layer (code UNRESOLVED_REFERENCE, `cells` = {that id}, `layer` unset), and then the
/// layer is unchanged. A plain value.
struct [[nodiscard]] EditResult {
    std::vector<Diagnostic> diagnostics;                      ///< one per id that names no cell; empty when ok()
    bool ok() const noexcept { return diagnostics.empty(); }  ///< The edit was made.
    explicit operator bool() const noexcept { return ok(); }  ///< ok()
    /// One line per diagnostic, "CODE: message" ("" when ok).
    std::string message() const;
};

/// Moves a cell in the depth order of its layer (3.10) to the front (drawn last), to the back,
/// or just in front of `below`. Fails (EditResult, the layer unchanged) when an id names no
/// cell of the layer. O(number of cells). Thread-safety: the layer is used by one thread.
EditResult moveToFront(Layer& layer, Id cell);
EditResult moveToBack(Layer& layer, Id cell);           ///< Moves `cell` to the back (drawn first); see moveToFront().
EditResult moveAbove(Layer& layer, Id cell, Id below);  ///< Moves `cell` just in front of `below`; see moveToFront().

/// A cell of an animated-cycle node: an edge with its orientation, or a vertex (None).
struct CycleCell {
    Id cell = 0;                                  ///< the vertex or edge
    Orientation orientation = Orientation::None;  ///< edges: Forward or Backward; vertices: None
};

/// An animated cycle that is a single node at every time (3.8): `cells` in time order,
/// alternating inbetween and key cells, starting and ending with an inbetween cell (e.g. the
/// inbetween closed edges of a boundary and the key closed edges between them, or inbetween
/// vertices and key vertices of a point). Each node is its own previous and next, joined to
/// its neighbours in the list by before/after links. Labels are 1..N.
AnimatedCycle timeChainCycle(const std::vector<CycleCell>& cells);

/// An animated cycle over one time span (3.8): `cells` around the boundary in order
/// (inbetween vertices and inbetween open edges alternating, or one inbetween closed edge),
/// joined circularly by previous/next links, without temporal links. Labels are 1..N.
AnimatedCycle ringCycle(const std::vector<CycleCell>& cells);

}  // namespace vac
VAC_API_END
