// SPDX-License-Identifier: MIT
// What every writer returns (spec 7.11): a writer either writes bytes that its own reader
// reads back as an equal document, or writes nothing and says why, with stable codes
// (UNWRITABLE_VALUE, UNWRITABLE_DEPTH_ORDER, UNWRITABLE_CELL, UNSUPPORTED_FORMAT, IO_ERROR)
// that name the layer, the cell and the value.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "vac/diagnostics.hpp"

VAC_API_BEGIN
namespace vac {

/// The encodings of .vac (spec 7, 10) and VPaint's .vec (appendix A). `Code` names and these
/// enumerator names are stable; their numeric values are fixed as written here.
enum class Format : std::uint8_t { Unknown = 0, Xml = 1, Binary = 2, Vec = 3 };
/// "xml", "binary", "vec" or "unknown".
const char* formatName(Format f) noexcept;

/// How to write, for every writer: encodeDocument() and writeDocumentFile() use `format`;
/// writeBinary() uses `compress` and `level`; writeVec() uses `lossy` and `densify`; writeXml()
/// has no options. Fields a writer does not use are ignored. A plain value.
struct WriteOptions {
    Format format = Format::Xml;  ///< encoding (encodeDocument(), writeDocumentFile())
    bool compress = false;        ///< binary only: zlib-compress the payload (spec 10.3)
    int level = -1;               ///< binary only: zlib level 0-9, -1 = the default (spec 10.3.2: level 1)
    /// .vec only: false: content .vec cannot hold as it is (non-integer key times, winding rules
    /// other than even-odd, a starting point on a before cycle, meta entries, non-integer colour
    /// channels, curves VPaint would thin on load, ...) is an error and nothing is written.
    /// true: it is approximated or dropped, and each loss is listed (VecWriteReport::lost, or
    /// the `lost` list of encodeDocument()). The .vac encodings never lose anything.
    bool lossy = false;
    /// .vec only: write every curve so that VPaint's load-time resampling keeps it as written
    /// (appendix A.3.4): segments longer than VPaint's sampling step (5) are split into equal
    /// pieces on their straight line (lossless, noted), and samples VPaint would drop (closer
    /// than 2.5 to the previous one) are left out (a loss, listed with the largest
    /// displacement). Curves VPaint itself wrote are left unchanged. false: curves are written
    /// as they are.
    bool densify = true;
    /// Binary only, uncompressed: write a time index (spec 10.9) so that BinaryRangeReader
    /// (vac/binary_index.hpp) can decode one frame or a time range alone. With `compress`
    /// the write is refused (UNSUPPORTED_FORMAT).
    bool timeIndex = false;
    std::size_t indexChunkCells = 4096;  ///< binary time index: about this many cells a chunk (spec 10.9.9)
    /// Binary only: threads that encode the cells of each layer, the calling thread included.
    /// 1: the calling thread alone. N > 1: N threads for every layer (at most one a cell).
    /// 0 (the default): one per core (std::thread::hardware_concurrency()) for layers of
    /// 16384 cells or more, the calling thread alone for the others. The bytes written do not
    /// depend on it. The threads are started and joined within the call; a layer written with
    /// a time index is encoded by the calling thread alone.
    unsigned threads = 0;
};

enum class WriteStatus : std::uint8_t {
    Ok,           ///< the bytes were written
    Unwritable,   ///< the document holds something the encoding cannot hold faithfully
    Unsupported,  ///< the encoding is unknown or not built into this library
    IoError,      ///< the file could not be written (writeDocumentFile)
};
const char* writeStatusName(WriteStatus s) noexcept;

/// The result of a writer, and the model of libvac's result family: a status, ok(), and the
/// diagnostics that say why. On failure nothing was appended to the output (and no file was
/// touched), and `diagnostics` holds one Fatal diagnostic per problem found, each with its
/// code, message, layer and cell (the first kWriteDiagnosticsMax problems; `dropped` counts
/// the rest). A plain value: copy it, keep it, compare it; distinct objects may be used from
/// distinct threads.
struct [[nodiscard]] WriteResult {
    WriteStatus status = WriteStatus::Ok;  ///< what happened
    std::vector<Diagnostic> diagnostics;   ///< one Fatal diagnostic per problem
    std::uint64_t dropped = 0;             ///< problems past kWriteDiagnosticsMax, only counted
    bool ok() const noexcept { return status == WriteStatus::Ok; }  ///< status == Ok: the bytes were written.
    explicit operator bool() const noexcept { return ok(); }        ///< ok()
    /// True when a diagnostic with this code was recorded.
    bool has(Code code) const noexcept;
    /// One line per diagnostic, "CODE: message", for tools and logs ("" when ok).
    std::string message() const;
    /// Records a problem: status becomes `s` (unless already failed) and a Fatal diagnostic
    /// with `code` is added.
    void fail(Code code, std::string message, int layer = -1, std::vector<Id> cells = {},
              WriteStatus s = WriteStatus::Unwritable);
};

/// Diagnostics a WriteResult keeps; further problems are only counted.
inline constexpr std::size_t kWriteDiagnosticsMax = 100;

// Inline: the internal write checks, linked into each library, call it.
inline void WriteResult::fail(Code code, std::string message, int layer, std::vector<Id> cells, WriteStatus s) {
    if (status == WriteStatus::Ok) status = s;
    if (diagnostics.size() >= kWriteDiagnosticsMax) {
        ++dropped;
        return;
    }
    Diagnostic d;
    d.code = code;
    d.severity = Severity::Fatal;
    d.message = std::move(message);
    d.layer = layer;
    d.cells = std::move(cells);
    diagnostics.push_back(std::move(d));
}

}  // namespace vac
VAC_API_END
