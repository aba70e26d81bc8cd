// SPDX-License-Identifier: MIT
// The time index of spec 10.9: its entries, how the writer plans chunks and their spans, how
// the entries are coded (the entry table, Document.time_table, field 6; the TimeChunk messages
// of Document.time_index, field 5, of earlier writers), and the checks a reader makes of them
// before it trusts one.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "binary/encoder.hpp"
#include "vac/diagnostics.hpp"
#include "vac/document.hpp"
#include "vac/query.hpp"

namespace vac::binary {

/// Field number of Document.time_index (spec/vac.proto).
inline constexpr std::uint32_t kTimeIndexField = 5;
/// Field number of Document.time_table, the entry table (spec 10.9.3).
inline constexpr std::uint32_t kTimeTableField = 6;
/// The table's header (record size, count) and the record fields this version defines
/// (table 10.5); a record may be longer, its further bytes are skipped.
inline constexpr std::size_t kTableHeaderSize = 8, kTableRecordSize = 64;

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

/// The entry table (spec 10.9.3, table 10.5) as field 6 of Document: what the writer emits.
void encodeTable(Encoder& e, const std::vector<IndexEntry>& entries);

/// The TimeIndex message of TimeChunk entries as field 5 of Document (spec 10.9.3, table
/// 10.4): the form of earlier writers, which readers still read.
void encodeIndex(Encoder& e, const std::vector<IndexEntry>& entries);

/// Parses the bytes of a TimeIndex message that the first pass found well-formed (spec
/// 10.4.5: last value wins, `cells` packed or not).
std::vector<IndexEntry> parseIndex(std::string_view bytes);

/// The index's entries as a reader uses them: parsed TimeChunk messages, or the records of an
/// entry table read in place, one at a time (nothing is parsed or allocated per entry).
class Entries {
public:
    Entries() = default;
    explicit Entries(std::vector<IndexEntry> parsed) : parsed_(std::move(parsed)) {}
    /// The records of a table whose size checkTable() accepted.
    static Entries ofTable(std::string_view table);
    std::size_t size() const { return table_ ? count_ : parsed_.size(); }
    bool fromTable() const { return table_ != nullptr; }
    IndexEntry operator[](std::size_t i) const { return table_ ? record(i) : parsed_[i]; }
    /// The span of entry i alone (the one thing a search by time reads of each).
    TimeSpan span(std::size_t i) const;

private:
    IndexEntry record(std::size_t i) const;
    std::vector<IndexEntry> parsed_;
    const unsigned char* table_ = nullptr;
    std::size_t count_ = 0, stride_ = 0;
};

/// The check of an entry table made on opening (spec 10.9.6, first item): its size is its
/// header's, a record has at least the fields of table 10.5. False with the reason.
bool checkTable(std::string_view table, std::string& why);

/// Where a layer's message content is in the payload, [begin, end).
struct LayerExtent {
    std::uint64_t begin = 0, end = 0;
};

/// A payload's index: the bytes of Document.time_index (field 5) and Document.time_table
/// (field 6), each an empty view (data() null) when absent.
struct IndexBytes {
    std::string_view chunks, table;
    bool present() const { return chunks.data() || table.data(); }
    /// Where the index starts in the payload (for diagnostics).
    std::string_view bytes() const { return table.data() ? table : chunks; }
};

/// No entry in particular (a fault of the whole index).
inline constexpr std::size_t entryNone = ~std::size_t{0};

/// The path of entry i of an index in diagnostics (spec 9.2.1): "/time_table/records[i]" or
/// "/time_index/chunks[i]"; the index's own path for entryNone.
std::string entryPath(const IndexBytes& index, std::size_t i);

/// The top level of a payload: each layer's extent, and the index bytes. False when the top
/// level is not well-formed.
bool topLevel(std::string_view payload, std::vector<LayerExtent>& layers, IndexBytes& index);

/// The entries of an index (spec 10.9.3): the table's records, else the parsed chunks. False,
/// with the reason, when the payload has both forms or the table's size is wrong (spec
/// 10.9.6, first item: INDEX_RANGE).
bool openEntries(const IndexBytes& index, Entries& entries, std::string& why);

/// The checks of spec 10.9.6, first item (no cell decoded): on opening for TimeChunk entries,
/// on the first read for a table. On the first entry that fails: false, with its index and
/// the reason.
bool checkEntries(std::string_view payload, const std::vector<LayerExtent>& layers, const Entries& entries,
                  std::size_t& bad, std::string& why);

/// The check of one chunk's bytes (spec 10.9.6, second item: whole cell fields in kind order,
/// then at most one curve_deltas; the counts of its entry). False, with the code (IndexRange
/// or IndexSpan) and the reason, when it fails.
bool checkChunk(std::string_view chunk, const IndexEntry& entry, Code& code, std::string& why);

/// The checks of spec 10.9.6 that need every cell, on the whole document the payload holds
/// (the entries passed checkEntries): counts, ids and that each span holds the need of its
/// cells (10.9.4). False with the entry at fault and the reason.
bool checkSpans(const Document& doc, const Entries& entries, std::size_t& bad, std::string& why);

}  // namespace vac::binary
