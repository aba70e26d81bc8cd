// SPDX-License-Identifier: MIT
// Interoperability with VPaint (spec/interop-vpaint.md, appendix A): import of .vec files of
// format 1.0 (written by VPaint 1.5), 1.6 and 1.7, and export to .vec 1.6 (1.7 when the
// document needs it). One .vec frame is one .vac time unit.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "vac/read.hpp"
#include "vac/write.hpp"

VAC_API_BEGIN
namespace vac {

/// What the importer learnt about the .vec file itself.
struct VecFileInfo {
    std::string version;       ///< the `version` attribute as written ("" when absent)
    std::uint32_t major = 0;   ///< version read from it (0.0 when absent or unreadable)
    std::uint32_t minor = 0;   ///< minor version read
    bool format10 = false;     ///< read with the 1.0 syntax (VPaint 1.5 files)
    std::uint32_t layers = 0;  ///< `<layer>` elements in the file
};

/// Imports a VPaint .vec file (appendix A.2). Never throws for bad input: XML errors are a
/// Fatal XML_SYNTAX; everything VPaint would misread, silently repair or crash on is a
/// diagnostic with line:column, and reading goes on. The source map points into the .vec,
/// so validator diagnostics on the result point there too. `bytes` is parsed in place.
ReadResult readVec(std::vector<char>&& bytes, const ReadOptions& options, Diagnostics& diags);
ReadResult readVec(std::vector<char>&& bytes, const ReadOptions& options, Diagnostics& diags, VecFileInfo* info);
/// Same, from bytes the caller keeps (only read during the call; copied once, as the parse is
/// in place).
ReadResult readVec(std::string_view bytes, const ReadOptions& options, Diagnostics& diags, VecFileInfo* info = nullptr);
ReadResult readVecFile(const std::string& path, const ReadOptions& options, Diagnostics& diags,
                       VecFileInfo* info = nullptr);

/// What the exporter did (appendix A.3).
struct VecWriteReport {
    std::string version;             ///< "1.6" or "1.7"
    std::vector<std::string> lost;   ///< content that was dropped or approximated
    std::vector<std::string> notes;  ///< lossless changes and things VPaint will do on load
};

/// Exports to .vec (options.lossy and options.densify; the other fields are ignored). Refuses
/// (UNWRITABLE_VALUE; `out` empty) when options.lossy is false and anything would be lost or
/// approximated (the message lists each loss), or when the document holds a number that is
/// not finite (in either mode; the message names where). Never writes a file the .vec reader
/// rejects. `report` (may be null) receives the version, losses and notes. Thread-safe for
/// distinct outputs; `doc` is only read.
WriteResult writeVec(const Document& doc, const WriteOptions& options, std::string& out,
                     VecWriteReport* report = nullptr);

}  // namespace vac
VAC_API_END
