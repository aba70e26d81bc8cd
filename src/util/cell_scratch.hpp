// One cell of each type: what a reader fills from an element's attributes, in any order,
// before the element's type decides which one becomes a cell of the document.
#pragma once

#include "vac/document.hpp"

namespace vac::detail {

struct CellScratch {
    KeyVertex kv;
    KeyEdge ke;
    KeyFace kf;
    InbetweenVertex iv;
    InbetweenEdge ie;
    InbetweenFace iff;
};

}  // namespace vac::detail
