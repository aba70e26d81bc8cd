// SPDX-License-Identifier: MIT
// Between the model and the generated Protobuf messages (spec 10.4, 10.5).
#pragma once

#include <string>

#include "binary/view.hpp"
#include "vac/read.hpp"

namespace vac::binary {

/// Model -> payload (encode.cpp): the wire bytes of spec 10.4 written directly, in the
/// canonical order of spec 10.5.6, appended to `out`; with indexChunkCells > 0, in chunks of
/// about that many cells with a time index (spec 10.9). False (with a message) only for a
/// model the format cannot express. `threads`: WriteOptions::threads.
bool encodePayload(const Document& doc, std::size_t indexChunkCells, unsigned threads, std::string& out,
                   std::string& error);

/// Byte offsets of the parts of a payload, from a walk of its wire format (wire.cpp):
/// offsets of each layer and of each cell, by kind, in payload order.
struct PayloadMap {
    std::uint64_t base = 0;  ///< offset of the payload in the container
    SourceMap map;           ///< filled when the walk succeeds
};

struct DecodeContext {
    const ReadOptions& options;
    Diagnostics& diags;
    ReadResult& result;
    bool newerMinor = false;                           ///< the file's minor version is newer than ours
    std::uint64_t payloadOffset = 0;                   ///< where the payload starts (for diagnostics)
    const std::vector<view::Layer>* layers = nullptr;  ///< from the first pass
};

/// Wire bytes -> model in one pass (decode.cpp), with every check of spec 10.5, for a
/// payload that scanPayload (check.hpp) accepted and whose cells it mapped into
/// ctx.result.sourceMap. Fills ctx.result.document; reports into ctx.diags; sets
/// ctx.result.status when a Fatal problem stops it. The cells' content is checked as it is
/// read: false (nothing reported) when a cell is not well-formed.
bool decodePayload(std::string_view payload, DecodeContext& ctx);

}  // namespace vac::binary
