// SPDX-License-Identifier: MIT
// Equality of the model's value types: bitwise for doubles (spec 2.3).
#include <cstring>

#include "vac/document.hpp"

namespace vac {

bool sameBits(double a, double b) {
    std::uint64_t x, y;
    std::memcpy(&x, &a, sizeof x);
    std::memcpy(&y, &b, sizeof y);
    return x == y;
}

bool operator==(const Vec2& a, const Vec2& b) { return sameBits(a.x, b.x) && sameBits(a.y, b.y); }
bool operator==(const Sample& a, const Sample& b) {
    return sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.width, b.width);
}
bool operator==(const Color& a, const Color& b) {
    return sameBits(a.r, b.r) && sameBits(a.g, b.g) && sameBits(a.b, b.b) && sameBits(a.a, b.a);
}
bool operator==(const Halfedge& a, const Halfedge& b) { return a.edge == b.edge && a.forward == b.forward; }
bool operator==(const Path& a, const Path& b) {
    return a.halfedges == b.halfedges && (!a.isVertex() || a.vertex == b.vertex);
}
bool operator==(const Cycle& a, const Cycle& b) {
    return a.halfedges == b.halfedges && (!a.isVertex() || a.vertex == b.vertex) && sameBits(a.s0, b.s0);
}
bool operator==(const AnimatedVertex& a, const AnimatedVertex& b) { return a.vertices == b.vertices; }
bool operator==(const AnimatedCycleNode& a, const AnimatedCycleNode& b) {
    return a.label == b.label && a.cell == b.cell && a.orientation == b.orientation && a.previous == b.previous &&
           a.next == b.next && a.before == b.before && a.after == b.after;
}
bool operator==(const AnimatedCycle& a, const AnimatedCycle& b) { return a.nodes == b.nodes; }
bool operator==(const ExtraAttribute& a, const ExtraAttribute& b) { return a.name == b.name && a.value == b.value; }
bool operator==(const Extras& a, const Extras& b) { return a.attributes == b.attributes && a.elements == b.elements; }

bool operator==(const KeyVertex& a, const KeyVertex& b) {
    return a.id == b.id && sameBits(a.time, b.time) && a.position == b.position && a.color == b.color &&
           a.extras == b.extras;
}
bool operator==(const KeyEdge& a, const KeyEdge& b) {
    return a.id == b.id && sameBits(a.time, b.time) && a.closed == b.closed &&
           (a.closed || (a.start == b.start && a.end == b.end)) && a.curve == b.curve && a.color == b.color &&
           a.extras == b.extras;
}
bool operator==(const KeyFace& a, const KeyFace& b) {
    return a.id == b.id && sameBits(a.time, b.time) && a.cycles == b.cycles && a.winding == b.winding &&
           a.color == b.color && a.extras == b.extras;
}
bool operator==(const InbetweenVertex& a, const InbetweenVertex& b) {
    return a.id == b.id && a.before == b.before && a.after == b.after && a.color == b.color && a.extras == b.extras;
}
bool operator==(const InbetweenEdge& a, const InbetweenEdge& b) {
    if (a.id != b.id || a.closed != b.closed || !(a.color == b.color) || !(a.extras == b.extras)) return false;
    if (a.closed) return a.beforeCycle == b.beforeCycle && a.afterCycle == b.afterCycle;
    return a.beforePath == b.beforePath && a.afterPath == b.afterPath && a.start == b.start && a.end == b.end;
}
bool operator==(const InbetweenFace& a, const InbetweenFace& b) {
    return a.id == b.id && a.beforeFaces == b.beforeFaces && a.afterFaces == b.afterFaces && a.cycles == b.cycles &&
           a.winding == b.winding && a.color == b.color && a.extras == b.extras;
}
bool operator==(const Background& a, const Background& b) {
    return a.color == b.color && a.image == b.image && a.position == b.position && a.cover == b.cover &&
           (a.cover || a.size == b.size) && a.repeat == b.repeat && sameBits(a.opacity, b.opacity) &&
           a.hold == b.hold && a.extras == b.extras;
}
bool operator==(const Layer& a, const Layer& b) {
    return a.name == b.name && a.visible == b.visible && a.background == b.background &&
           a.keyVertices == b.keyVertices && a.keyEdges == b.keyEdges && a.keyFaces == b.keyFaces &&
           a.inbetweenVertices == b.inbetweenVertices && a.inbetweenEdges == b.inbetweenEdges &&
           a.inbetweenFaces == b.inbetweenFaces && a.order == b.order && a.extras == b.extras;
}
bool operator==(const Playback& a, const Playback& b) {
    return sameBits(a.start, b.start) && sameBits(a.end, b.end) && sameBits(a.fps, b.fps) && a.mode == b.mode &&
           a.subframes == b.subframes && a.extras == b.extras;
}
bool operator==(const Canvas& a, const Canvas& b) {
    return sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.width, b.width) && sameBits(a.height, b.height) &&
           a.extras == b.extras;
}
bool operator==(const MetaEntry& a, const MetaEntry& b) { return a.key == b.key && a.value == b.value; }
bool operator==(const Document& a, const Document& b) {
    return a.versionMajor == b.versionMajor && a.versionMinor == b.versionMinor && a.meta == b.meta &&
           a.playback == b.playback && a.canvas == b.canvas && a.layers == b.layers && a.extras == b.extras;
}

}  // namespace vac
