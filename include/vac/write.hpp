// SPDX-License-Identifier: MIT
// What every writer returns (spec 7.11): a writer either writes bytes that its own reader
// reads back as an equal document, or writes nothing and says why, with stable codes
// (UNWRITABLE_VALUE, UNWRITABLE_DEPTH_ORDER, UNWRITABLE_CELL, UNSUPPORTED_FORMAT, IO_ERROR)
// that name the layer, the cell and the value.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "vac/diagnostics.hpp"

VAC_API_BEGIN
namespace vac {

enum class WriteStatus : std::uint8_t {
    Ok,           ///< the bytes were written
    Unwritable,   ///< the document holds something the encoding cannot hold faithfully
    Unsupported,  ///< the encoding is unknown or not built into this library
    IoError,      ///< the file could not be written (writeDocumentFile)
};
const char* writeStatusName(WriteStatus s);

/// The result of a writer. On failure nothing was appended to the output (and no file was
/// touched), and `diagnostics` holds one Fatal diagnostic per problem found, each with its
/// code, message, layer and cell (the first kWriteDiagnosticsMax problems; `dropped` counts
/// the rest). A plain value: copy it, keep it, compare it.
struct [[nodiscard]] WriteResult {
    WriteStatus status = WriteStatus::Ok;
    std::vector<Diagnostic> diagnostics;
    std::uint64_t dropped = 0;
    bool ok() const { return status == WriteStatus::Ok; }
    /// True when a diagnostic with this code was recorded.
    bool has(Code code) const;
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
