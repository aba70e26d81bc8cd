// SPDX-License-Identifier: MIT
// Building a document in code, without writing XML: what a third-party exporter uses.
#pragma once

#include <initializer_list>
#include <vector>

#include "vac/document.hpp"

VAC_API_BEGIN
namespace vac {

/// Appends cells to a layer, keeping its depth order (each new cell goes in front) and
/// handing out fresh ids (one more than the largest id in the layer, unless given).
/// The builder does not check invariants: run vac::validate() on the result. It never fails
/// and never throws except std::bad_alloc.
///
/// Lifetime: a builder made from a document and a layer index looks the layer up on every
/// call, so it stays right when `doc.layers` grows (which moves the layers); the document must
/// outlive it and keep a layer at that index. A builder made from a Layer writes to that
/// object: use it for a layer that does not move while the builder is used (a local Layer,
/// not an element of doc.layers). Builders cannot be made from temporaries.
/// Thread-safety: a builder and its layer are used by one thread at a time.
class LayerBuilder {
public:
    /// Builds into doc.layers[layer] (layer < doc.layers.size(), also at every later call).
    LayerBuilder(Document& doc, std::size_t layer);
    /// Builds into `layer`, which must not move or be destroyed while the builder is used.
    explicit LayerBuilder(Layer& layer);
    LayerBuilder(Document&& doc, std::size_t layer) = delete;
    explicit LayerBuilder(Layer&& layer) = delete;

    /// The layer being built.
    Layer& layer() noexcept { return doc_ ? doc_->layers[index_] : *layer_; }

    /// Each of these appends one cell with a fresh id (nextId()) in front of the others and
    /// returns its id. Ids they are given (vertices, edges, faces) are not checked.
    Id keyVertex(double time, Vec2 position, Color color = {});
    Id keyOpenEdge(double time, Id start, Id end, std::vector<Sample> curve, Color color = {});  ///< A key open edge.
    Id keyClosedEdge(double time, std::vector<Sample> curve,
                     Color color = {});  ///< A key closed edge (curve ends where it starts).
    /// A key face.
    Id keyFace(double time, std::vector<Cycle> cycles, Color color = {}, WindingRule winding = WindingRule::EvenOdd);
    Id inbetweenVertex(Id before, Id after, Color color = {});  ///< An inbetween vertex between two key vertices.
    /// An inbetween open edge between two paths.
    Id inbetweenOpenEdge(Path before, Path after, AnimatedVertex start, AnimatedVertex end, Color color = {});
    Id inbetweenClosedEdge(Cycle before, Cycle after,
                           Color color = {});  ///< An inbetween closed edge between two cycles.
    /// An inbetween face.
    Id inbetweenFace(std::vector<Id> beforeFaces, std::vector<Id> afterFaces, std::vector<AnimatedCycle> cycles,
                     Color color = {}, WindingRule winding = WindingRule::EvenOdd);

    /// Appends a fully specified cell (its id is used as given).
    CellRef add(KeyVertex cell);
    CellRef add(KeyEdge cell);          ///< Appends a key edge.
    CellRef add(KeyFace cell);          ///< Appends a key face.
    CellRef add(InbetweenVertex cell);  ///< Appends an inbetween vertex.
    CellRef add(InbetweenEdge cell);    ///< Appends an inbetween edge.
    CellRef add(InbetweenFace cell);    ///< Appends an inbetween face.

    /// The id the next generated cell gets.
    Id nextId() const noexcept { return next_; }

private:
    Document* doc_ = nullptr;  // with index_: the layer, looked up on every call
    std::size_t index_ = 0;
    Layer* layer_ = nullptr;  // or this one
    Id next_ = 0;
    Id take(Id used);
};

inline Halfedge forward(Id edge) { return Halfedge{edge, true}; }
inline Halfedge backward(Id edge) { return Halfedge{edge, false}; }
Path vertexPath(Id vertex);
Path halfedgePath(std::vector<Halfedge> halfedges);
Cycle steinerCycle(Id vertex);
Cycle halfedgeCycle(std::vector<Halfedge> halfedges, double s0 = 0.0);

}  // namespace vac
VAC_API_END
