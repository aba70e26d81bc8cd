// SPDX-License-Identifier: MIT
// Reading a static SVG picture as one key drawing (vac/animation.hpp) for the animation
// builder (spec/authoring.md 13.5, informative). Several SVG files of one animation, each a
// key drawing at its own time, with element ids as identities, build an animation:
//
//     std::vector<vac::KeyDrawing> keys;
//     for (each file f at time t) {
//         vac::SvgImport in = vac::readSvgDrawingFile(f);   // check in.ok(), print in.warnings
//         in.drawing.time = t;
//         keys.push_back(std::move(in.drawing));
//     }
//     vac::AnimationResult a = vac::buildAnimation(keys);
//
// What is read: <path> (every command, absolute and relative: M L H V C S Q T A Z), <rect>
// (with rx/ry), <circle>, <ellipse>, <line>, <polyline>, <polygon>, nested <g> and <svg>
// with `transform` (matrix, translate, scale, rotate with or without a centre, skewX, skewY,
// lists of them), fill and stroke colours (#rgb, #rrggbb, rgb(), rgba(), the CSS colour
// names, currentColor), fill-rule, stroke-width, opacity, fill-opacity, stroke-opacity,
// display and visibility, both as presentation attributes and in `style` (which wins). Curves
// and arcs are flattened to polylines that stay within `tolerance` of the true curve, after
// the transform. Each subpath becomes a stroke; a filled element also becomes a region
// bounded by its subpaths (13.5).
//
// What VAC cannot hold is reported in `warnings`, one per element and reason, never dropped
// silently: gradients and patterns (the fallback colour is used when given, else the paint is
// dropped), text, images, <use>, filters, clip paths, masks, markers, dashes (drawn solid),
// CSS style sheets, units relative to fonts or viewports, and path data errors (the path is
// kept up to the error, as SVG renderers do). Editor data (inkscape:, sodipodi: and other
// foreign namespaces, <metadata>, <defs>, <title>, <desc>) is ignored without warnings.
//
// Errors: text that is not well-formed XML or whose root is not <svg> gives `error` and an
// empty drawing. Thread-safety: the functions share no state. The results own their data.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vac/animation.hpp"
#include "vac/document.hpp"

VAC_API_BEGIN
namespace vac {

/// How SVG is read.
struct SvgImportOptions {
    /// Largest distance between a flattened curve or arc and the true one, in the drawing's
    /// final coordinates (the root viewBox's units). At least 1e-6.
    double tolerance = 0.1;
    /// Largest number of points flattening may make for the whole picture (a bound on memory
    /// and time for hostile input); past it, paths are cut with a warning.
    std::size_t maxPoints = 10000000;
};

/// Something of the SVG that the drawing does not hold.
struct SvgWarning {
    std::size_t line = 0;  ///< 1-based line of the element (0: the document)
    std::string element;   ///< element name, e.g. "text"
    std::string id;        ///< its id, when it has one
    std::string message;   ///< what was not read, and why
};

/// The result of an SVG import: ok(), or `error`; `warnings` are its other diagnostics. A
/// plain value.
struct [[nodiscard]] SvgImport {
    KeyDrawing drawing;  ///< time 0; set the time before building an animation
    /// The root's viewBox (or its width and height), when given: the animation's canvas.
    std::optional<Canvas> canvas;
    std::vector<SvgWarning> warnings;                         ///< what VAC cannot hold, one per element and reason
    std::string error;                                        ///< empty when the SVG was read
    bool ok() const noexcept { return error.empty(); }        ///< No error.
    explicit operator bool() const noexcept { return ok(); }  ///< ok()
};

/// Reads SVG text.
SvgImport readSvgDrawing(std::string_view text, const SvgImportOptions& options = {});
/// Reads an SVG file (error when it cannot be read).
SvgImport readSvgDrawingFile(const std::string& path, const SvgImportOptions& options = {});

/// "line L: <element id="ID">: message", one line per warning.
std::string formatSvgWarnings(const std::vector<SvgWarning>& warnings);

}  // namespace vac
VAC_API_END
