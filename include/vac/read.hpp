// SPDX-License-Identifier: MIT
// What every reader (XML, binary, VPaint .vec) shares: options, resource limits, the
// source map that ties cells back to where they were written, and the result type.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vac/diagnostics.hpp"
#include "vac/document.hpp"

VAC_API_BEGIN
namespace vac {

/// Resource limits a reader enforces before it allocates (spec 8). Exceeding one is a
/// Fatal diagnostic with its own LIMIT_* code. Defaults fit any real animation.
struct Limits {
    std::uint64_t maxBytes = 4ull << 30;          ///< input bytes (after decompression)
    std::uint32_t maxLayers = 10000;              ///< layers in a document
    std::uint64_t maxCells = 50000000;            ///< per layer
    std::uint64_t maxSamplesPerCurve = 10000000;  ///< samples of one curve
    std::uint64_t maxListLength = 10000000;       ///< halfedges, cycles, ids in one list
    std::uint64_t maxNodesPerCycle = 10000000;    ///< nodes of one animated cycle
    std::uint32_t maxDepth = 64;                  ///< element nesting (XML)
    std::uint64_t maxStringBytes = 16ull << 20;   ///< one string or kept extension
    std::uint64_t maxCompressionRatio = 1000;     ///< binary: inflated / deflated bytes
};

/// How to read: limits, and what to do with unknown content.
struct ReadOptions {
    Limits limits;  ///< resource limits (spec 8)
    /// Keep unknown attributes and elements in Extras (default). When false they are
    /// reported and dropped.
    bool keepExtras = true;
};

/// Maps a position in the input to line:column. Built by the XML reader from the original
/// bytes (1-based lines and byte columns, spec 9.2).
class LineIndex {
public:
    LineIndex() = default;
    explicit LineIndex(const char* data, std::size_t size);  ///< Indexes the line starts of the input.
    void locate(std::uint64_t offset, std::uint32_t& line,
                std::uint32_t& column) const;       ///< Line and column (1-based, bytes) of an offset.
    bool empty() const { return starts_.empty(); }  ///< Built from no input.

private:
    std::vector<std::uint64_t> starts_;  // offset of the first byte of each line
};

/// Where each cell was written: one byte offset per cell, parallel to the layer's typed
/// arrays. Filled by readers; empty for documents built in code.
struct SourceMap {
    /// Where one layer and its cells were written.
    struct LayerMap {
        std::uint64_t offset = kNoOffset;           ///< offset of the layer element
        PerKind<std::vector<std::uint64_t>> cells;  ///< offsets of the cells of each kind
    };
    std::vector<LayerMap> layers;  ///< one per layer of the document
    LineIndex lines;               ///< empty for binary input
    bool binary = false;           ///< read from a binary container (offsets, no lines)

    /// Location of a cell (unknown location when the map has none).
    Location locate(int layer, CellRef ref) const;
    Location locateOffset(std::uint64_t offset) const;  ///< Location of a byte offset.
};

enum class ReadStatus : std::uint8_t {
    Ok,  ///< a document was read (it may still have Error diagnostics)
    IoError,
    SyntaxError,  ///< not well-formed / not a container we can decode
    NotVac,
    UnsupportedVersion,
    LimitExceeded,
};
const char* readStatusName(ReadStatus s) noexcept;

/// The result of a reader: its status, the document and where each cell was written. The
/// diagnostics are in the Diagnostics sink the caller passed to the reader (a reader reports
/// into it as it goes, so that limits, folding and overrides apply). Ok means a document was
/// read; it may still hold Error diagnostics (run validate() on it with the same sink). On any
/// other status `document` is empty and the sink holds a Fatal diagnostic that says why. A
/// plain value that owns everything it holds.
struct [[nodiscard]] ReadResult {
    ReadStatus status = ReadStatus::Ok;                            ///< what happened
    Document document;                                             ///< the document read (empty unless ok())
    SourceMap sourceMap;                                           ///< where each cell was written
    bool ok() const noexcept { return status == ReadStatus::Ok; }  ///< status == Ok
    explicit operator bool() const noexcept { return ok(); }       ///< ok()
};

/// Reads a whole file into memory. Returns Ok; IoError when the file cannot be opened or
/// read (an IO_ERROR diagnostic says why); LimitExceeded when it has more than `maxBytes`
/// bytes (a LIMIT_BYTES diagnostic). The status does not depend on which codes `diags`
/// keeps. Thread-safe for distinct `out` and `diags`.
[[nodiscard]] ReadStatus readFile(const std::string& path, std::vector<char>& out, std::uint64_t maxBytes,
                                  Diagnostics& diags);

}  // namespace vac
VAC_API_END
