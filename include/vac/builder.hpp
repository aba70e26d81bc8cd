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
/// The builder does not check invariants: run vac::validate() on the result.
class LayerBuilder {
public:
    explicit LayerBuilder(Layer& layer);

    Id keyVertex(double time, Vec2 position, Color color = {});
    Id keyOpenEdge(double time, Id start, Id end, std::vector<Sample> curve, Color color = {});
    Id keyClosedEdge(double time, std::vector<Sample> curve, Color color = {});
    Id keyFace(double time, std::vector<Cycle> cycles, Color color = {},
               WindingRule winding = WindingRule::EvenOdd);
    Id inbetweenVertex(Id before, Id after, Color color = {});
    Id inbetweenOpenEdge(Path before, Path after, AnimatedVertex start, AnimatedVertex end,
                         Color color = {});
    Id inbetweenClosedEdge(Cycle before, Cycle after, Color color = {});
    Id inbetweenFace(std::vector<Id> beforeFaces, std::vector<Id> afterFaces,
                     std::vector<AnimatedCycle> cycles, Color color = {},
                     WindingRule winding = WindingRule::EvenOdd);

    /// Appends a fully specified cell (its id is used as given).
    CellRef add(KeyVertex cell);
    CellRef add(KeyEdge cell);
    CellRef add(KeyFace cell);
    CellRef add(InbetweenVertex cell);
    CellRef add(InbetweenEdge cell);
    CellRef add(InbetweenFace cell);

    /// The id the next generated cell gets.
    Id nextId() const { return next_; }

private:
    Layer& layer_;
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
