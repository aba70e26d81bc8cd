#include "vac/document.hpp"

namespace vac {

const char* cellTypeName(CellType type) {
    switch (type) {
        case CellType::KeyVertex: return "key-vertex";
        case CellType::KeyOpenEdge: return "key-open-edge";
        case CellType::KeyClosedEdge: return "key-closed-edge";
        case CellType::KeyFace: return "key-face";
        case CellType::InbetweenVertex: return "inbetween-vertex";
        case CellType::InbetweenOpenEdge: return "inbetween-open-edge";
        case CellType::InbetweenClosedEdge: return "inbetween-closed-edge";
        case CellType::InbetweenFace: return "inbetween-face";
    }
    return "?";
}


CellType Layer::typeOf(CellRef ref) const {
    switch (ref.kind) {
        case CellKind::KeyVertex: return CellType::KeyVertex;
        case CellKind::KeyEdge:
            return keyEdges[ref.index].closed ? CellType::KeyClosedEdge : CellType::KeyOpenEdge;
        case CellKind::KeyFace: return CellType::KeyFace;
        case CellKind::InbetweenVertex: return CellType::InbetweenVertex;
        case CellKind::InbetweenEdge:
            return inbetweenEdges[ref.index].closed ? CellType::InbetweenClosedEdge
                                                    : CellType::InbetweenOpenEdge;
        case CellKind::InbetweenFace: return CellType::InbetweenFace;
    }
    return CellType::KeyVertex;
}

std::size_t Document::cellCount() const {
    std::size_t n = 0;
    for (const Layer& l : layers) n += l.cellCount();
    return n;
}

}  // namespace vac
