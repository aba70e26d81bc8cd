// SPDX-License-Identifier: MIT
// Where the content of each <layer> lies in a document already checked well-formed (7.1), cut
// between the layer's children into pieces of about a given size: the XML reader parses the
// rest of the document once and the layers' content one piece at a time, so that the parser's
// tree never holds more than one piece of the cells.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "vac/diagnostics.hpp"
#include "vac/document.hpp"

namespace vac::xml {

struct LayerBody {
    std::size_t begin = 0;  ///< the byte after the '>' of <layer ...>
    std::size_t end = 0;    ///< the '<' of </layer> (begin for <layer/>)
    /// Piece i is [i ? cuts[i-1] : begin, cuts[i]); every piece but the last ends with the '>'
    /// of a child (or of a comment, PI or CDATA section) of the layer.
    std::vector<std::size_t> cuts;
    std::size_t cellElements = 0;  ///< children whose name `isCell` accepted (at most maxCells)
    PerKind<std::size_t> cells;    ///< the same by kind
};

/// The content of every child element of the root named "layer", in document order, for bytes
/// that passed checkWellFormed. `isCell(name, type)` classifies a child's NUL-terminated name.
/// False when a layer's content cannot be parsed apart exactly as the whole document would be
/// (text that is not whitespace after its last child, or a U+FEFF where a piece would start):
/// the caller then parses the whole document.
bool findLayerBodies(const char* data, std::size_t size, std::size_t pieceBytes, std::size_t maxCells,
                     bool (*isCell)(const char* name, CellType& type), std::vector<LayerBody>& out);

/// The input without the content of its layers (each <layer ...> directly followed by its end
/// tag), for pugixml to parse in place: a copy, so that the input's bytes stay where they are
/// for the pieces, with the map back to input offsets.
struct Skeleton {
    std::vector<LayerBody> bodies;
    std::vector<char> bytes;
    /// Each run of the input copied: (offset in bytes, offset in the input), in order.
    std::vector<std::pair<std::size_t, std::size_t>> runs;

    /// Fills bytes and runs from the input and `bodies`.
    void build(const char* data, std::size_t size);
    /// The input offset of a byte of `bytes` (one past its end included); kNoOffset for a
    /// pointer outside it.
    std::uint64_t offsetOf(const char* p) const;
};

}  // namespace vac::xml
