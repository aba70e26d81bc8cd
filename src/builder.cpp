// SPDX-License-Identifier: MIT
#include "vac/builder.hpp"

#include <algorithm>

namespace vac {

namespace {

Id firstFreeId(const Layer& layer) {
    Id next = 0;
    for (CellRef r : layer.order)
        if (layer.contains(r)) next = std::max<Id>(next, layer.idOf(r) + 1);
    return next;
}

}  // namespace

LayerBuilder::LayerBuilder(Document& doc, std::size_t layer)
    : doc_(&doc), index_(layer), next_(firstFreeId(doc.layers[layer])) {}

LayerBuilder::LayerBuilder(Layer& layer) : layer_(&layer), next_(firstFreeId(layer)) {}

Id LayerBuilder::take(Id used) {
    if (used >= next_) next_ = used + 1;
    return used;
}

template <class T>
static CellRef append(Layer& layer, std::vector<T>& cells, CellKind kind, T&& cell) {
    CellRef ref{kind, static_cast<std::uint32_t>(cells.size())};
    cells.push_back(std::move(cell));
    layer.order.push_back(ref);
    return ref;
}

CellRef LayerBuilder::add(KeyVertex c) {
    take(c.id);
    Layer& l = layer();
    return append(l, l.keyVertices, CellKind::KeyVertex, std::move(c));
}
CellRef LayerBuilder::add(KeyEdge c) {
    take(c.id);
    Layer& l = layer();
    return append(l, l.keyEdges, CellKind::KeyEdge, std::move(c));
}
CellRef LayerBuilder::add(KeyFace c) {
    take(c.id);
    Layer& l = layer();
    return append(l, l.keyFaces, CellKind::KeyFace, std::move(c));
}
CellRef LayerBuilder::add(InbetweenVertex c) {
    take(c.id);
    Layer& l = layer();
    return append(l, l.inbetweenVertices, CellKind::InbetweenVertex, std::move(c));
}
CellRef LayerBuilder::add(InbetweenEdge c) {
    take(c.id);
    Layer& l = layer();
    return append(l, l.inbetweenEdges, CellKind::InbetweenEdge, std::move(c));
}
CellRef LayerBuilder::add(InbetweenFace c) {
    take(c.id);
    Layer& l = layer();
    return append(l, l.inbetweenFaces, CellKind::InbetweenFace, std::move(c));
}

Id LayerBuilder::keyVertex(double time, Vec2 position, Color color) {
    KeyVertex c;
    c.id = next_;
    c.time = time;
    c.position = position;
    c.color = color;
    add(std::move(c));
    return next_ - 1;
}

Id LayerBuilder::keyOpenEdge(double time, Id start, Id end, std::vector<Sample> curve, Color color) {
    KeyEdge c;
    c.id = next_;
    c.time = time;
    c.start = start;
    c.end = end;
    c.curve = std::move(curve);
    c.color = color;
    add(std::move(c));
    return next_ - 1;
}

Id LayerBuilder::keyClosedEdge(double time, std::vector<Sample> curve, Color color) {
    KeyEdge c;
    c.id = next_;
    c.time = time;
    c.closed = true;
    c.curve = std::move(curve);
    c.color = color;
    add(std::move(c));
    return next_ - 1;
}

Id LayerBuilder::keyFace(double time, std::vector<Cycle> cycles, Color color, WindingRule winding) {
    KeyFace c;
    c.id = next_;
    c.time = time;
    c.cycles = std::move(cycles);
    c.color = color;
    c.winding = winding;
    add(std::move(c));
    return next_ - 1;
}

Id LayerBuilder::inbetweenVertex(Id before, Id after, Color color) {
    InbetweenVertex c;
    c.id = next_;
    c.before = before;
    c.after = after;
    c.color = color;
    add(std::move(c));
    return next_ - 1;
}

Id LayerBuilder::inbetweenOpenEdge(Path before, Path after, AnimatedVertex start, AnimatedVertex end, Color color) {
    InbetweenEdge c;
    c.id = next_;
    c.beforePath = std::move(before);
    c.afterPath = std::move(after);
    c.start = std::move(start);
    c.end = std::move(end);
    c.color = color;
    add(std::move(c));
    return next_ - 1;
}

Id LayerBuilder::inbetweenClosedEdge(Cycle before, Cycle after, Color color) {
    InbetweenEdge c;
    c.id = next_;
    c.closed = true;
    c.beforeCycle = std::move(before);
    c.afterCycle = std::move(after);
    c.color = color;
    add(std::move(c));
    return next_ - 1;
}

Id LayerBuilder::inbetweenFace(std::vector<Id> beforeFaces, std::vector<Id> afterFaces,
                               std::vector<AnimatedCycle> cycles, Color color, WindingRule winding) {
    InbetweenFace c;
    c.id = next_;
    c.beforeFaces = std::move(beforeFaces);
    c.afterFaces = std::move(afterFaces);
    c.cycles = std::move(cycles);
    c.color = color;
    c.winding = winding;
    add(std::move(c));
    return next_ - 1;
}

Path vertexPath(Id vertex) {
    Path p;
    p.vertex = vertex;
    return p;
}
Path halfedgePath(std::vector<Halfedge> halfedges) {
    Path p;
    p.halfedges = std::move(halfedges);
    return p;
}
Cycle steinerCycle(Id vertex) {
    Cycle c;
    c.vertex = vertex;
    return c;
}
Cycle halfedgeCycle(std::vector<Halfedge> halfedges, double s0) {
    Cycle c;
    c.halfedges = std::move(halfedges);
    c.s0 = s0;
    return c;
}

}  // namespace vac
