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
    /// false: content .vec cannot express (non-integer key times, winding rules other than
    /// even-odd, a starting point on a before cycle, ...) is an error and nothing is written.
    /// true: it is approximated or dropped, and each loss is listed in the report.
    bool lossy = false;
    /// Insert evenly spaced samples on the straight line of every curve segment longer than
    /// VPaint's sampling step (5), so that VPaint's load-time resampling keeps the polyline
    /// as it is (appendix A.3). Curves written by VPaint are left unchanged by this.
    bool densify = true;
};

/// What the exporter did (appendix A.3).
struct VecWriteReport {
    std::string version;                ///< "1.6" or "1.7"
    std::vector<std::string> lost;      ///< content that was dropped or approximated
    std::vector<std::string> notes;     ///< lossless changes and things VPaint will do on load
    std::string error;                  ///< why nothing was written (when writeVec returns false)
};

/// Exports to .vec. Returns false (and nothing useful in `out`) when the document cannot
/// be expressed and options.lossy is false, or holds non-finite numbers.
bool writeVec(const Document& doc, const VecWriteOptions& options, std::string& out, VecWriteReport& report);
/// Strict export (options.lossy = false) with the default options; `error` says why not.
bool writeVec(const Document& doc, std::string& out, std::string& error);

}  // namespace vac
VAC_API_END
