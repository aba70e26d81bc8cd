// SPDX-License-Identifier: MIT
// Interoperability with VPaint (spec/interop-vpaint.md, appendix A): import of .vec files of
// format 1.0 (written by VPaint 1.5), 1.6 and 1.7, and export to .vec 1.6 (1.7 when the
// document needs it). One .vec frame is one .vac time unit.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vac/read.hpp"

VAC_API_BEGIN
namespace vac {

/// What the importer learnt about the .vec file itself.
struct VecFileInfo {
    std::string version;       ///< the `version` attribute as written ("" when absent)
    std::uint32_t major = 0;   ///< version read from it (0.0 when absent or unreadable)
    std::uint32_t minor = 0;
    bool format10 = false;     ///< read with the 1.0 syntax (VPaint 1.5 files)
    std::uint32_t layers = 0;  ///< <layer> elements in the file
};

/// Imports a VPaint .vec file (appendix A.2). Never throws for bad input: XML errors are a
/// Fatal XML_SYNTAX; everything VPaint would misread, silently repair or crash on is a
/// diagnostic with line:column, and reading goes on. The source map points into the .vec,
/// so validator diagnostics on the result point there too. `bytes` is parsed in place.
ReadResult readVec(std::vector<char>&& bytes, const ReadOptions& options, Diagnostics& diags);
ReadResult readVec(std::vector<char>&& bytes, const ReadOptions& options, Diagnostics& diags,
                   VecFileInfo* info);
ReadResult readVecFile(const std::string& path, const ReadOptions& options, Diagnostics& diags,
                       VecFileInfo* info = nullptr);

struct VecWriteOptions {
    /// false: content .vec cannot hold as it is (non-integer key times, winding rules other
    /// than even-odd, a starting point on a before cycle, meta entries, non-integer colour
    /// channels, curves VPaint would thin on load, ...) is an error and nothing is written.
    /// true: it is approximated or dropped, and each loss is listed in the report's `lost`.
    bool lossy = false;
    /// Write every curve so that VPaint's load-time resampling keeps it as written (appendix
    /// A.3.4): segments longer than VPaint's sampling step (5) are split into equal pieces on
    /// their straight line (lossless, noted), and samples VPaint would drop (closer than 2.5
    /// to the previous one) are left out (a loss, listed with the largest displacement).
    /// Curves VPaint itself wrote are left unchanged. false: curves are written as they are.
    bool densify = true;
};

/// What the exporter did (appendix A.3).
struct VecWriteReport {
    std::string version;                ///< "1.6" or "1.7"
    std::vector<std::string> lost;      ///< content that was dropped or approximated
    std::vector<std::string> notes;     ///< lossless changes and things VPaint will do on load
    std::string error;                  ///< why nothing was written (when writeVec returns false)
};

/// Exports to .vec. Returns false (and nothing useful in `out`; `report.error` says why) when
/// options.lossy is false and anything would be lost or approximated, or when the document
/// holds a number that is not finite (in either mode; the error names where). Never writes
/// a file the .vec reader rejects. Thread-safe for distinct outputs; `doc` is only read.
bool writeVec(const Document& doc, const VecWriteOptions& options, std::string& out, VecWriteReport& report);
/// Strict export (options.lossy = false) with the default options: writes only what .vec holds
/// without loss; `error` says why not.
bool writeVec(const Document& doc, std::string& out, std::string& error);

}  // namespace vac
VAC_API_END
