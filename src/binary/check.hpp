// SPDX-License-Identifier: MIT
// The first pass of the reader over a payload (spec 10.4.5, 10.5.2): is it well-formed
// Protobuf for vac.proto, and do its layer and cell counts stay within the limits? Also
// records where each layer and cell starts (the source map). The decoder runs only on a
// payload this pass accepts, so that a malformed payload gives BAD_PAYLOAD and nothing else,
// and the limits hold before the model's storage is allocated (spec 8.3).
#pragma once

#include <string>
#include <string_view>

#include "binary/view.hpp"
#include "vac/read.hpp"

namespace vac::binary {

struct Scan {
    bool wellFormed = true;
    bool limited = false;  ///< a limit is exceeded: `limit` says which
    Code limit = Code::LimitBytes;
    std::string limitMessage;
    std::uint64_t limitAt = 0;        ///< payload offset
    std::vector<view::Layer> layers;  ///< each layer's fields but its cells (those are in the map)
};

/// `base` is the payload's offset in the file (offsets in `map` are file offsets).
Scan scanPayload(std::string_view payload, std::uint64_t base, const Limits& limits, SourceMap& map);

/// True when every cell of `map` is well-formed (`payload` starts at file offset `base`).
bool cellsWellFormed(std::string_view payload, std::uint64_t base, const SourceMap& map);

/// True when `bytes` is a well-formed message of the given cell kind inside a document
/// (two levels down), with every sub-message and packed array of vac.proto well-formed.
bool cellWellFormed(CellKind kind, std::string_view bytes);

/// The messages of vac.proto whose well-formedness the reader decides on its own.
enum class Message { Document, Layer, KeyVertex, KeyEdge, KeyFace, InbetweenVertex, InbetweenEdge, InbetweenFace };
Message cellMessage(CellKind kind);

/// True when `bytes` is a well-formed message `m` (spec 10.4.5 rule 6), from the schema of
/// vac.proto: which fields of each message are sub-messages and packed arrays. `depth` is
/// the nesting budget: kMaxDepth for a message parsed on its own, kMaxDepth - L for one at
/// level L of a document.
bool wellFormed(Message m, std::string_view bytes, int depth = wire::kMaxDepth);

/// Where a malformed payload fails (spec 10.5.4): the first malformed cell or fault of the
/// document and layer levels in payload order, else the first malformed layer, else the
/// payload itself (offset 0, empty path). Layers and cells are checked at their level in the
/// document. Offsets are payload offsets.
WireError diagnoseMalformed(std::string_view payload);

}  // namespace vac::binary
