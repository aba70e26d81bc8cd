// SPDX-License-Identifier: MIT
// The time index of spec 10.9: its entries, how the writer plans chunks and their spans, how
// the entries are coded (Document.time_index, field 5), and the checks a reader makes of
// them before it trusts one.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "binary/encoder.hpp"
#include "vac/diagnostics.hpp"
#include "vac/document.hpp"
#include "vac/query.hpp"

namespace vac::binary {

/// Field number of Document.time_index (spec/vac.proto).
inline constexpr std::uint32_t kTimeIndexField = 5;

/// One TimeChunk (spec 10.9.3, table 10.4).
struct IndexEntry {
    std::uint64_t layer = 0;
    std::uint64_t offset = 0, length = 0;  ///< payload offsets
    double start = 0.0, end = 0.0;         ///< the span
    std::uint64_t cells[6] = {0, 0, 0, 0, 0, 0};
    std::size_t cellCounts = 0;  ///< how many counts the entry had (must be 6)
    std::uint64_t minId = 0, maxId = 0;
    std::uint64_t total() const;
};

/// own(c) of spec 10.9.4 for every cell, in flat order (the kinds in field order, each
/// array in order), and each cell's boundary as flat numbers. False when a boundary does not
/// resolve, points to a cell that is not earlier in that order, or a time is not finite.
bool ownSpans(const Layer& layer, std::vector<TimeSpan>& own, std::vector<std::vector<std::size_t>>& bounds);

/// need(c) of spec 10.9.4 for every cell, in the flat order of ownSpans(); false as there.
bool needSpans(const Layer& layer, std::vector<TimeSpan>& need);

/// The writer's chunks of one layer (spec 10.9.9): cell ranges and their entries (spans, counts
/// and ids filled; layer and byte range left to the encoder). About `target` cells a chunk.
void planChunks(const Layer& layer, std::size_t target, std::vector<CellRange>& ranges,
                std::vector<IndexEntry>& entries);

/// The TimeIndex message as field 5 of Document.
void encodeIndex(Encoder& e, const std::vector<IndexEntry>& entries);

/// Parses the bytes of a TimeIndex message that the first pass found well-formed (spec
/// 10.4.5: last value wins, `cells` packed or not).
std::vector<IndexEntry> parseIndex(std::string_view bytes);

/// Where a layer's message content is in the payload, [begin, end).
struct LayerExtent {
    std::uint64_t begin = 0, end = 0;
};

/// The top level of a payload: each layer's extent, and the TimeIndex bytes (empty view,
/// data() null, when there is none). False when the top level is not well-formed.
bool topLevel(std::string_view payload, std::vector<LayerExtent>& layers, std::string_view& index);

/// The checks of spec 10.9.6 made on opening (no cell decoded). On the first entry that fails:
/// false, with its index and the reason.
bool checkEntries(std::string_view payload, const std::vector<LayerExtent>& layers,
                  const std::vector<IndexEntry>& entries, std::size_t& bad, std::string& why);

/// The check of one chunk's bytes (spec 10.9.6, second item: whole cell fields in kind order,
/// then at most one curve_deltas; the counts of its entry). False, with the code (IndexRange
/// or IndexSpan) and the reason, when it fails.
bool checkChunk(std::string_view chunk, const IndexEntry& entry, Code& code, std::string& why);

/// The checks of spec 10.9.6 that need every cell, on the whole document the payload holds
/// (the entries passed checkEntries): counts, ids and that each span holds the need of its
/// cells (10.9.4). False with the entry at fault and the reason.
bool checkSpans(const Document& doc, const std::vector<IndexEntry>& entries, std::size_t& bad, std::string& why);

}  // namespace vac::binary
