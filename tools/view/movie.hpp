// SPDX-License-Identifier: MIT
// The frames of an animation as shared shapes (for vac-view, the HTML report and the
// animated SVG): the drawables of render.hpp at a list of times, with coordinates rounded
// to a fixed-point grid, each distinct drawable stored once and every frame a list of
// shape indices. A cell that does not change between frames is one shape.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vac/document.hpp"
#include "vac/render.hpp"

namespace vacview {

struct Box {
    double x = 0, y = 0, width = 1, height = 1;
};

struct Movie {
    Box box;                    ///< the canvas, else the extent of everything drawn
    double scale = 10;          ///< fixed-point units per scene unit
    std::vector<double> times;  ///< one per frame
    /// Distinct drawables, coordinates already rounded to the grid.
    std::vector<vac::Drawable> shapes;
    /// Each shape's record in the player's byte encoding (spec/viewing.md B.2).
    std::vector<std::string> records;
    /// Per frame, the shapes drawn back to front.
    std::vector<std::vector<std::uint32_t>> frames;
    std::size_t skipped = 0;  ///< cells left out over all frames (invalid input only)
};

/// Frames of `doc` at `times`, every layer included (visible or not), caps as discs (as
/// renderSvg() draws them).
Movie buildMovie(const vac::Document& doc, const std::vector<double>& times, double scale = 10);

/// The playback's frame times (FrameBuilder::playbackTimes), each split into `subframes` steps.
std::vector<double> playbackTimes(const vac::Document& doc, int subframes);

/// The frame box a static SVG of `doc` uses when there is a canvas.
bool canvasBox(const vac::Document& doc, Box& box);

/// "rgb(r,g,b)" with channels rounded and clamped as renderSvg() writes them.
std::string rgb(const vac::Color& c);
double alpha(const vac::Color& c);
/// A number as renderSvg() writes it: at most `decimals` digits after the point.
void appendNum(std::string& s, double v, int decimals = 3);
/// Text escaped for HTML and XML content and attribute values.
std::string escape(const std::string& s);
std::string base64(const std::string& bytes);

/// `<svg xmlns=".." viewBox=".." width=".." height="..">` of a box: one unit one pixel, or
/// scaled to fit width × height when both are positive.
void appendSvgOpen(std::string& s, const Box& box, double width = 0, double height = 0);
/// LEB128 unsigned and zigzag signed integers, as the player's data stores them.
void appendVarint(std::string& s, std::uint64_t v);
void appendZigzag(std::string& s, std::int64_t v);

/// The SVG elements of one shape, as renderSvg() writes a drawable; `extra` is added as
/// attributes of the outer element.
void appendShapeSvg(std::string& s, const vac::Drawable& d, const std::string& extra = {});

}  // namespace vacview
