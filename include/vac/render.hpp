// SPDX-License-Identifier: MIT
// What a renderer draws at a time t: the visible cells of a document, in depth order, as plain
// drawables (spec/evaluation.md 6.19, informative). A stroke is its centre line with widths and
// the variable-width outline polygon of 6.15 (bisector joins, round caps); a face is its rings
// with the winding rule. Everything comes from the time slice (6.12): the drawables of a valid
// VAC are exactly what its slice draws. renderSvg() (svg.hpp) writes these drawables.
//
// Typical use, for a player:
//
//     vac::FrameBuilder frames(doc);            // evaluators built once
//     vac::Frame f;
//     for (double t : frames.playbackTimes()) {
//         frames.frameAt(t, f);                  // reuses f's storage
//         for (const vac::Drawable& d : f.drawables) draw(d);
//     }
//
// Errors: a cell that cannot be evaluated (invalid input only) is left out and listed in
// Frame::skipped; nothing throws except std::bad_alloc. Run vac::validate() first to know the
// input is valid.
//
// Lifetimes and threads: a FrameBuilder keeps a reference to the document, which must outlive
// it and must not change while it exists. frameAt() is const and keeps nothing between calls
// beyond what the Evaluator's const queries keep (per-thread scratch only): several threads
// may call it on one FrameBuilder at once, each with its own Frame.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "vac/document.hpp"
#include "vac/eval.hpp"
#include "vac/slice.hpp"

VAC_API_BEGIN
namespace vac {

/// How drawables are made.
struct RenderOptions {
    /// Target distance between the samples of interpolated curves (6.4). The default is
    /// the normative one; a larger step draws faster and coarser.
    double ds = 2.0;
    /// Round caps of open strokes also as half-circles of this many segments inside the
    /// outline polygon, so that one polygon fills the whole stroke. 0: the outline stops
    /// at the end samples and the caps are only given as discs (Stroke::caps), as the SVG
    /// renderer draws them. At most 256.
    int capSegments = 8;
    /// Skip layers whose `visible` is false.
    bool visibleLayersOnly = true;
};

/// A disc (a round cap, or a stroke of one sample).
struct Disc {
    Vec2 centre;          ///< centre
    double radius = 0.0;  ///< radius (half the width)
};

/// A stroke: an edge at t drawn as a filled variable-width outline (6.15).
struct StrokeShape {
    /// Centre line: the edge's samples at t (x, y, full width). A closed edge repeats its
    /// first sample at the end.
    std::vector<Sample> centreLine;
    bool closed = false;  ///< a closed edge
    /// The outline, to be filled with the nonzero rule: one ring for an open edge (left side
    /// forward, then the right side back, with the caps when capSegments > 0), two rings for
    /// a closed edge (left forward, right backward). Every ring closes implicitly (its last
    /// point is not a copy of its first). A stroke of one distinct point has no outline, or
    /// with capSegments > 0 its disc as a polygon of 2·capSegments points.
    std::vector<std::vector<Vec2>> outline;
    /// Round caps of an open edge: a disc of the end width at each end (one disc for a
    /// stroke of one distinct point). Empty for closed edges.
    std::vector<Disc> caps;
};

/// A filled region: a face at t.
struct FaceShape {
    /// One ring per cycle of the face with at least three points (Steiner cycles and
    /// degenerate cycles enclose nothing and are left out); rings close implicitly.
    std::vector<std::vector<Vec2>> rings;
    /// The winding rule applied to all rings together (5.4).
    WindingRule winding = WindingRule::EvenOdd;  ///< winding rule (spec 3.8)
};

enum class DrawableKind : std::uint8_t { Stroke, Face };

/// One visible cell at t. Vertices are not drawn and have no drawable.
struct Drawable {
    DrawableKind kind = DrawableKind::Stroke;  ///< stroke or face
    int layer = 0;                             ///< index in Document::layers
    Id cell = 0;                               ///< id of the source cell
    CellType type = CellType::KeyOpenEdge;     ///< type of the source cell (key or inbetween)
    Color color;                               ///< stroke colour of edges, fill colour of faces
    StrokeShape stroke;                        ///< kind == Stroke
    FaceShape face;                            ///< kind == Face
};

/// Everything drawn at one time: drawables back to front, layers bottom to top. ok() when
/// nothing was left out (a member of the result family: `skipped` is its diagnostics). A
/// plain value.
struct [[nodiscard]] Frame {
    double time = 0.0;                ///< the time drawn
    std::vector<Drawable> drawables;  ///< back to front
    /// Cells that could not be evaluated (invalid input only), as the slice reports them.
    std::vector<SliceSkip> skipped;
    bool ok() const noexcept { return skipped.empty(); }      ///< Nothing was left out.
    explicit operator bool() const noexcept { return ok(); }  ///< ok()
};

/// The drawables of every key edge and key face of a layer, whatever their times, in depth
/// order: what renderSvg() draws for a slice. Every edge and face gives one drawable, even
/// when it has nothing to fill (no samples, only Steiner cycles); the layer's `visible`
/// flag is not looked at. `layerIndex` tags them; they are appended to `out`.
void appendKeyCellDrawables(const Layer& layer, int layerIndex, const RenderOptions& options,
                            std::vector<Drawable>& out);

/// Evaluators of a document built once, for frames at many times.
class FrameBuilder {
public:
    explicit FrameBuilder(const Document& doc, RenderOptions options = {});  ///< Builds the evaluators of `doc` once.
    /// Deleted: the builder would outlive the temporary document it refers to.
    explicit FrameBuilder(const Document&& doc, RenderOptions options = {}) = delete;
    ~FrameBuilder();
    FrameBuilder(const FrameBuilder&) = delete;
    FrameBuilder& operator=(const FrameBuilder&) = delete;

    const Document& document() const noexcept;                          ///< The document drawn.
    const RenderOptions& options() const noexcept { return options_; }  ///< The options given at construction.

    /// The drawables at t; `out` is overwritten, and the storage of its drawables reused (a
    /// player that keeps one Frame allocates little after the first frames).
    void frameAt(double t, Frame& out) const;
    Frame frameAt(double t) const;  ///< The drawables at t, in a new Frame.
    /// The same for one layer only (index in Document::layers; out of range: an empty frame).
    void layerFrameAt(std::size_t layer, double t, Frame& out) const;

    /// The times of the playback's frames (spec 2.4; a time unit is one frame): start,
    /// start + 1, ... up to end (subframes are not listed). Without playback settings (or
    /// with end < start): every whole time from the first to the last key time of the
    /// document, rounded outwards; empty for a document without key cells. At most 10^7 times.
    std::vector<double> playbackTimes() const;

private:
    DocumentEvaluator evaluator_;
    RenderOptions options_;
    void appendLayer(std::size_t layer, double t, Frame& out, std::size_t& used) const;
};

/// The drawables of a document at t, building the evaluators once for this call.
Frame frameAt(const Document& doc, double t, const RenderOptions& options = {});

}  // namespace vac
VAC_API_END
