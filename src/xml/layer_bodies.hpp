// SPDX-License-Identifier: MIT
// Where the content of each <layer> lies, found during the well-formedness pass (7.1), cut
// between the layer's children into pieces of about a given size: the XML reader parses the
// rest of the document once and the layers' content one piece at a time, so that the parser's
// tree never holds more than one piece of the cells.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>
#include <utility>
#include <vector>

#include "util/xml_wellformed.hpp"
#include "vac/diagnostics.hpp"
#include "vac/document.hpp"

namespace vac::xml {

inline constexpr std::uint8_t kNotACell = 0xFF;

struct LayerBody {
    std::size_t begin = 0;  ///< the byte after the '>' of <layer ...>
    std::size_t end = 0;    ///< the '<' of </layer> (begin for <layer/>)
    /// Piece i is [i ? cuts[i-1] : begin, cuts[i]); every piece but the last ends with the '>'
    /// of a child (or of a comment, PI or CDATA section) of the layer.
    std::vector<std::size_t> cuts;
    std::size_t cellElements = 0;  ///< children whose name `isCell` accepted (at most maxCells)
    PerKind<std::size_t> cells;    ///< the same by kind
    /// The CellType of each child element in order (kNotACell for other elements), up to the
    /// one that makes cellElements reach maxCells.
    std::vector<std::uint8_t> types;
};

/// Finds the content of every child element of the root named "layer", in document order,
/// while checkWellFormed reads the document (pass it as the outline), so that nothing scans
/// the input again. `isCell(name, type)` classifies the name of a child. The bodies
/// hold only when the pass returns true and exact() is true: exact() is false when a layer's
/// content cannot be parsed apart exactly as the whole document would be (text that is not
/// whitespace after its last child, or a U+FEFF where a piece would start), and the caller
/// then parses the whole document.
class LayerBodyFinder final : public OutlineObserver {
public:
    LayerBodyFinder(const char* data, std::size_t size, std::size_t pieceBytes, std::size_t maxCells,
                    bool (*isCell)(std::string_view name, CellType& type), std::vector<LayerBody>& out);

    bool exact() const { return exact_; }

    void startTag(std::size_t depth, const char* name, std::size_t nameLength, std::size_t end, bool empty) override;
    void endTag(std::size_t depth, std::size_t begin, std::size_t end) override;
    void otherMarkup(std::size_t depth, std::size_t end) override;

private:
    const char* data_;
    std::size_t size_;
    std::size_t pieceBytes_;
    std::size_t maxCells_;
    bool (*isCell_)(std::string_view, CellType&);
    std::vector<LayerBody>& out_;
    bool exact_ = true;
    bool inBody_ = false;         // out_.back() is the layer whose content is being read
    std::size_t pieceStart_ = 0;  // where the piece being grown starts
    std::size_t lastEnd_ = 0;     // one past the last item of the layer's content
    void itemEnded(std::size_t end);
};

/// The layers' bodies of `data` as the reader finds them: the 7.1 pass with a LayerBodyFinder.
/// False when the document is not well-formed or a body cannot be cut exactly.
bool findLayerBodies(const char* data, std::size_t size, std::size_t pieceBytes, std::size_t maxCells,
                     bool (*isCell)(std::string_view name, CellType& type), std::vector<LayerBody>& out);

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
