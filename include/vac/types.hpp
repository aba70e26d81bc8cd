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

/// Label of a node inside one animated cycle; kNullLabel encodes "_" (no node).
using NodeLabel = std::uint32_t;
inline constexpr NodeLabel kNullLabel = 0xFFFFFFFFu;

struct Vec2 {
    double x = 0.0;
    double y = 0.0;
};

/// One sample of a sampled curve: centre-line position and full stroke width.
struct Sample {
    double x = 0.0;
    double y = 0.0;
    double width = 0.0;
};

/// Colour: r, g, b in [0, 255], a in [0, 1] (spec 3.9). Default: opaque black.
struct Color {
    double r = 0.0;
    double g = 0.0;
    double b = 0.0;
    double a = 1.0;
};

/// Winding rule of a face (spec 3.8).
enum class WindingRule : std::uint8_t { EvenOdd, NonZero, Positive, Negative };

/// A key edge traversed in one direction: forward = from start vertex to end vertex.
struct Halfedge {
    Id edge = 0;
    bool forward = true;
};

/// A path (spec 3.5): a single key vertex when `halfedges` is empty, otherwise a chain of
/// open halfedges.
struct Path {
    std::vector<Halfedge> halfedges;
    Id vertex = 0;  ///< only meaningful when halfedges is empty
    bool isVertex() const { return halfedges.empty(); }
};

/// A cycle (spec 3.6): a Steiner vertex when `halfedges` is empty; otherwise either one
/// closed halfedge repeated N times or a circular chain of open halfedges. `s0` is the
/// starting point, a fraction of the cycle's arclength in [0, 1).
struct Cycle {
    std::vector<Halfedge> halfedges;
    Id vertex = 0;  ///< only meaningful when halfedges is empty
    double s0 = 0.0;
    bool isVertex() const { return halfedges.empty(); }
};

/// An animated vertex (spec 3.7): inbetween vertex ids in chronological order.
struct AnimatedVertex {
    std::vector<Id> vertices;
};

/// Orientation of an animated-cycle node. Edge nodes must be Forward or Backward; vertex
/// nodes must be None (spec 3.8). Kept tri-state so a reader never loses what was written.
enum class Orientation : std::uint8_t { None, Forward, Backward };

/// One node of an animated cycle. Links are labels of nodes of the same cycle.
struct AnimatedCycleNode {
    NodeLabel label = 0;
    Id cell = 0;
    Orientation orientation = Orientation::None;
    NodeLabel previous = kNullLabel;
    NodeLabel next = kNullLabel;
    NodeLabel before = kNullLabel;  ///< kNullLabel = none
    NodeLabel after = kNullLabel;   ///< kNullLabel = none
};

/// An animated cycle (spec 3.8). The first node is the starting node n0.
struct AnimatedCycle {
    std::vector<AnimatedCycleNode> nodes;
};

/// Content the reader did not know, kept so that a round trip loses nothing (spec 7.4).
struct ExtraAttribute {
    std::string name;
    std::string value;
};
struct Extras {
    std::vector<ExtraAttribute> attributes;
    std::vector<std::string> elements;  ///< each one complete XML element, verbatim
    bool empty() const { return attributes.empty() && elements.empty(); }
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
