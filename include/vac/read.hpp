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
    std::uint32_t maxLayers = 10000;
    std::uint64_t maxCells = 50000000;            ///< per layer
    std::uint64_t maxSamplesPerCurve = 10000000;
    std::uint64_t maxListLength = 10000000;       ///< halfedges, cycles, ids in one list
    std::uint64_t maxNodesPerCycle = 10000000;    ///< nodes of one animated cycle
    std::uint32_t maxDepth = 64;                  ///< element nesting (XML)
    std::uint64_t maxStringBytes = 16ull << 20;   ///< one string or kept extension
    std::uint64_t maxCompressionRatio = 1000;     ///< binary: inflated / deflated bytes
};

struct ReadOptions {
    Limits limits;
    /// Keep unknown attributes and elements in Extras (default). When false they are
    /// reported and dropped.
    bool keepExtras = true;
};

/// Maps a position in the input to line:column. Built by the XML reader from the original
/// bytes (1-based lines and byte columns, spec 9.2).
class LineIndex {
public:
    LineIndex() = default;
    explicit LineIndex(const char* data, std::size_t size);
    void locate(std::uint64_t offset, std::uint32_t& line, std::uint32_t& column) const;
    bool empty() const { return starts_.empty(); }

private:
    std::vector<std::uint64_t> starts_;  // offset of the first byte of each line
};

/// Where each cell was written: one byte offset per cell, parallel to the layer's typed
/// arrays. Filled by readers; empty for documents built in code.
struct SourceMap {
    struct LayerMap {
        std::uint64_t offset = kNoOffset;
        PerKind<std::vector<std::uint64_t>> cells;  ///< offsets of the cells of each kind
    };
    std::vector<LayerMap> layers;
    LineIndex lines;  ///< empty for binary input
    bool binary = false;

    /// Location of a cell (unknown location when the map has none).
    Location locate(int layer, CellRef ref) const;
    Location locateOffset(std::uint64_t offset) const;
};

enum class ReadStatus : std::uint8_t {
    Ok,           ///< a document was read (it may still have Error diagnostics)
    IoError,
    SyntaxError,  ///< not well-formed / not a container we can decode
    NotVac,
    UnsupportedVersion,
    LimitExceeded,
};
const char* readStatusName(ReadStatus s);

struct ReadResult {
    ReadStatus status = ReadStatus::Ok;
    Document document;
    SourceMap sourceMap;
    bool ok() const { return status == ReadStatus::Ok; }
};

/// Reads a whole file into memory. Returns Ok; IoError when the file cannot be opened or
/// read (an IO_ERROR diagnostic says why); LimitExceeded when it has more than `maxBytes`
/// bytes (a LIMIT_BYTES diagnostic). The status does not depend on which codes `diags`
/// keeps. Thread-safe for distinct `out` and `diags`.
ReadStatus readFile(const std::string& path, std::vector<char>& out, std::uint64_t maxBytes,
                    Diagnostics& diags);
/// readFile() == ReadStatus::Ok.
bool readFileBytes(const std::string& path, std::vector<char>& out, std::uint64_t maxBytes,
                   Diagnostics& diags);

}  // namespace vac
VAC_API_END
