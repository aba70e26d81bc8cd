// SPDX-License-Identifier: MIT
// Time-range access to binary .vac files (spec/binary.md 10.9): one frame, or the cells of a
// time range, of a long animation without decoding the rest. Files written with
// WriteOptions::timeIndex carry the index this needs; other files still read, whole.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "vac/read.hpp"
#include "vac/render.hpp"
#include "vac/slice.hpp"
#include "vac/validate.hpp"

VAC_API_BEGIN
namespace vac {

/// One chunk of a time index (spec 10.9.3) as the reader found it on opening.
struct TimeChunkInfo {
    std::size_t layer = 0;     ///< index of the layer the chunk's cells belong to
    double start = 0.0;        ///< first time of the span (every time that needs the chunk)
    double end = 0.0;          ///< last time of the span
    std::uint64_t offset = 0;  ///< file offset of the chunk's bytes
    std::uint64_t length = 0;  ///< number of bytes of the chunk
    std::uint64_t cells = 0;   ///< number of cells in the chunk
};

/// A binary .vac file opened for reading by time (spec 10.9.5). Opening maps the file and
/// reads its header and finds its time index: no cell is decoded. For an entry table (what
/// WriteOptions::timeIndex writes, spec 10.9.3) opening reads the table's header only, so its
/// cost does not depend on the size of the file, and the first read checks the records (one
/// pass over fixed-size records); the entries of earlier writers (TimeChunk messages) are
/// parsed and checked on opening, at a cost that grows with their number (one per about 4096
/// cells). Each read then decodes the chunks it needs. The checks of spec 10.9.6 are made
/// before anything is returned: a read that meets a lying index (INDEX_RANGE, INDEX_SPAN)
/// fails and returns no document, no slice and no frame. The payload's CRC-32 is not checked (it needs every byte:
/// validate a file from an untrusted source once with the full reader).
///
/// Thread-safety: the const member functions may run concurrently, each with its own sink.
/// Lifetime: fromBytes() readers use the caller's bytes, which must outlive the reader.
class BinaryRangeReader {
public:
    /// Maps `path` and checks its header (spec 10.2.6 but the CRC-32) and its index as far as
    /// opening does (spec 10.9.6, first item). Null when the file cannot be opened, is no
    /// binary .vac, or its header or index is wrong: the diagnostics say why (IO_ERROR,
    /// BAD_MAGIC, ..., INDEX_RANGE).
    static std::unique_ptr<BinaryRangeReader> open(const std::string& path, const ReadOptions& options,
                                                   Diagnostics& diags);
    /// The same over bytes in memory.
    static std::unique_ptr<BinaryRangeReader> fromBytes(std::string_view bytes, const ReadOptions& options,
                                                        Diagnostics& diags);
    ~BinaryRangeReader();
    BinaryRangeReader(const BinaryRangeReader&) = delete;
    BinaryRangeReader& operator=(const BinaryRangeReader&) = delete;

    /// False for a file without a time index (written without one, or compressed): every
    /// read below then decodes the whole payload, with every check of readBinary().
    bool indexed() const;
    /// Reads the whole file (readBinary) to check the whole index (spec 10.9.6), including what
    /// a range read cannot see: that every span holds the need of each of its cells (10.9.4).
    /// False, with INDEX_RANGE or INDEX_SPAN (or the codes that stopped the read), when it does
    /// not hold. True for a file without an index.
    bool checkIndex(Diagnostics& diags) const;
    /// The index's chunks as its entries say (empty when not indexed; not checked: see
    /// checkIndex), made on the first call (opening does not pay for them); the reference
    /// stays valid as long as the reader.
    const std::vector<TimeChunkInfo>& chunks() const;

    /// The document of the times [t0, t1] (spec 10.9.5): the cells those times need, with the
    /// layers' other fields and the depth order restricted to them. Its slice at any t in
    /// [t0, t1] is the slice of the whole document. Diagnostics have file offsets. Not ok()
    /// (status SyntaxError, nothing in the document) when a chunk does not match its entry.
    ReadResult readRange(double t0, double t1, Diagnostics& diags) const;

    /// The slice at t (vac/slice.hpp) of readRange(t, t). False when that read fails.
    bool sliceAt(double t, SliceResult& out, Diagnostics& diags) const;
    /// The drawables at t (vac/render.hpp) of readRange(t, t). False when that read fails.
    bool frameAt(double t, Frame& out, Diagnostics& diags, const RenderOptions& options = {}) const;
    /// Validates the document of [t0, t1] with the rules spec 10.9.7 says a range can check;
    /// the reader's own diagnostics are in `diags` too. A failed read counts as an error.
    ValidateSummary validateRange(double t0, double t1, const ValidateOptions& options, Diagnostics& diags) const;

private:
    struct Impl;
    explicit BinaryRangeReader(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace vac
VAC_API_END
