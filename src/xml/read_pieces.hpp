// SPDX-License-Identifier: MIT
// The size of the pieces in which the XML reader parses the layers' content (src/xml/reader.cpp,
// xml/layer_bodies.hpp), and a read with another size, for tests and fuzz targets: what is read
// (document, source map, diagnostics) is the same for every size; only memory and speed differ.
#pragma once

#include <cstddef>
#include <vector>

#include "vac/xml.hpp"

namespace vac::xml {

/// About the bytes of one piece in vac::readXml (a piece ends after the first child that
/// reaches it).
inline constexpr std::size_t kPieceBytes = std::size_t(1) << 20;

/// vac::readXml with pieces of about `pieceBytes` bytes (1: one child each), or with the whole
/// document parsed at once when `pieceBytes` is 0 (the reference the pieces are compared with).
ReadResult readXmlInPieces(std::vector<char>&& buffer, const ReadOptions& options, Diagnostics& diags,
                           std::size_t pieceBytes);

}  // namespace vac::xml
