// SPDX-License-Identifier: MIT
// Plain value types of the VAC data model (spec/vac-format.md, chapter 3).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vac/export.hpp"

VAC_API_BEGIN
namespace vac {

/// A cell identifier as written in the file. Unique within one layer (spec 3.2).
/// Valid ids are 0..kMaxId.
using Id = std::uint32_t;
inline constexpr Id kMaxId = 2147483647u;

/// The largest part of a format version MAJOR.MINOR (spec 7.3): the binary header holds each
/// part in 16 bits, so every encoding reads and writes 0..kMaxVersionPart.
inline constexpr std::uint32_t kMaxVersionPart = 65535u;

/// Label of a node inside one animated cycle; kNullLabel encodes "_" (no node).
using NodeLabel = std::uint32_t;
inline constexpr NodeLabel kNullLabel = 0xFFFFFFFFu;

/// A point or vector in scene coordinates.
struct Vec2 {
    double x = 0.0;  ///< x, scene units (y down)
    double y = 0.0;  ///< y, scene units (y down)
};

/// One sample of a sampled curve: centre-line position and full stroke width.
struct Sample {
    double x = 0.0;      ///< x of the centre line
    double y = 0.0;      ///< y of the centre line
    double width = 0.0;  ///< full stroke width (>= 0)
};

/// Colour (spec 3.9): sRGB channels r, g, b in [0, 255] (not [0, 1]), not premultiplied by the
/// alpha a in [0, 1] (0 transparent, 1 opaque). Channels are doubles and may hold fractions.
/// Default: opaque black. Every cell has one: the stroke colour of vertices and edges, the
/// fill colour of faces (Layer::colorOf()).
struct Color {
    double r = 0.0;  ///< red, 0-255
    double g = 0.0;  ///< green, 0-255
    double b = 0.0;  ///< blue, 0-255
    double a = 1.0;  ///< alpha, 0-1
};

/// Winding rule of a face (spec 3.8).
enum class WindingRule : std::uint8_t { EvenOdd, NonZero, Positive, Negative };

/// A key edge traversed in one direction: forward = from start vertex to end vertex.
struct Halfedge {
    Id edge = 0;          ///< id of a key edge
    bool forward = true;  ///< traversed from start to end vertex
};

/// A path (spec 3.5): a single key vertex when `halfedges` is empty, otherwise a chain of
/// open halfedges.
struct Path {
    std::vector<Halfedge> halfedges;                     ///< the chain; empty for a single vertex
    Id vertex = 0;                                       ///< only meaningful when halfedges is empty
    bool isVertex() const { return halfedges.empty(); }  ///< a path of one vertex
};

/// A cycle (spec 3.6): a Steiner vertex when `halfedges` is empty; otherwise either one
/// closed halfedge repeated N times or a circular chain of open halfedges. `s0` is the
/// starting point, a fraction of the cycle's arclength in [0, 1).
struct Cycle {
    std::vector<Halfedge> halfedges;                     ///< the halfedges; empty for a Steiner vertex
    Id vertex = 0;                                       ///< only meaningful when halfedges is empty
    double s0 = 0.0;                                     ///< starting point, fraction of the arclength in [0, 1)
    bool isVertex() const { return halfedges.empty(); }  ///< a Steiner cycle
};

/// An animated vertex (spec 3.7): inbetween vertex ids in chronological order.
struct AnimatedVertex {
    std::vector<Id> vertices;  ///< inbetween vertex ids, earliest first
};

/// Orientation of an animated-cycle node. Edge nodes must be Forward or Backward; vertex
/// nodes must be None (spec 3.8). Kept tri-state so a reader never loses what was written.
enum class Orientation : std::uint8_t { None, Forward, Backward };

/// One node of an animated cycle. Links are labels of nodes of the same cycle.
struct AnimatedCycleNode {
    NodeLabel label = 0;                          ///< label, unique within the cycle
    Id cell = 0;                                  ///< the inbetween or key vertex or edge
    Orientation orientation = Orientation::None;  ///< edge nodes: direction; vertex nodes: None
    NodeLabel previous = kNullLabel;              ///< previous node in space
    NodeLabel next = kNullLabel;                  ///< next node in space
    NodeLabel before = kNullLabel;                ///< kNullLabel = none
    NodeLabel after = kNullLabel;                 ///< kNullLabel = none
};

/// An animated cycle (spec 3.8). The first node is the starting node n0.
struct AnimatedCycle {
    std::vector<AnimatedCycleNode> nodes;  ///< the nodes; the first is n0
};

/// Content the reader did not know, kept so that a round trip loses nothing (spec 7.4).
struct ExtraAttribute {
    std::string name;   ///< qualified name as written
    std::string value;  ///< value as written (unescaped)
};
/// Everything kept for one element: its unknown attributes and child elements.
struct Extras {
    std::vector<ExtraAttribute> attributes;                                ///< unknown attributes, in document order
    std::vector<std::string> elements;                                     ///< each one complete XML element, verbatim
    bool empty() const { return attributes.empty() && elements.empty(); }  ///< nothing kept
};

bool operator==(const Vec2& a, const Vec2& b);
bool operator==(const Sample& a, const Sample& b);
bool operator==(const Color& a, const Color& b);
bool operator==(const Halfedge& a, const Halfedge& b);
bool operator==(const Path& a, const Path& b);
bool operator==(const Cycle& a, const Cycle& b);
bool operator==(const AnimatedVertex& a, const AnimatedVertex& b);
bool operator==(const AnimatedCycleNode& a, const AnimatedCycleNode& b);
bool operator==(const AnimatedCycle& a, const AnimatedCycle& b);
bool operator==(const ExtraAttribute& a, const ExtraAttribute& b);
bool operator==(const Extras& a, const Extras& b);

/// Bitwise equality of doubles: what "identical document" means (spec 2.3).
bool sameBits(double a, double b);

}  // namespace vac
VAC_API_END
