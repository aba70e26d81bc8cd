// SPDX-License-Identifier: MIT
// Reports of vac-validate: one text line per diagnostic, statistics, and the JSON report
// whose schema is spec/report.schema.json (spec 9.4).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "vac/diagnostics.hpp"
#include "vac/document.hpp"

VAC_API_BEGIN
namespace vac {

/// Counts and times of a document, for reports and `vac-info`.
struct Statistics {
    std::size_t layers = 0;              ///< layers
    std::array<std::size_t, 8> cells{};  ///< indexed by CellType
    std::size_t samples = 0;             ///< samples of key edges
    std::size_t animatedCycleNodes = 0;  ///< nodes of animated cycles
    std::optional<double> firstTime;     ///< earliest key time
    std::optional<double> lastTime;      ///< latest key time
    std::vector<double> keyTimes;        ///< distinct key times, sorted
};
Statistics computeStatistics(const Document& doc);

/// "file:line:col: error CODE: message (cell 12, t=7) [x20]"
std::string formatDiagnostic(const std::string& file, const Diagnostic& d);

/// One file's entry of the JSON report.
struct FileReport {
    std::string file;                          ///< the file name, as given
    std::string format;                        ///< "xml", "binary", "vec" or "unknown"
    bool readable = false;                     ///< a document was read
    const Diagnostics* diagnostics = nullptr;  ///< its diagnostics (must outlive reportJson())
    std::optional<Statistics> statistics;      ///< its statistics, when a document was read
};
std::string reportJson(const std::vector<FileReport>& files);

/// JSON string literal of s (quotes included). Bytes of s that are not UTF-8 are written as
/// the text `\xNN` (spec 9.6), so the result is always valid JSON.
std::string jsonString(const std::string& s);

/// s as reports print it (spec 9.6): valid UTF-8, with every byte that is not part of a
/// well-formed UTF-8 sequence, and every C0 control character and DEL, shown as `\xNN`.
/// Diagnostics already hold report text; use this for other input-derived text (file names).
std::string reportText(std::string_view s);

}  // namespace vac
VAC_API_END
