// SPDX-License-Identifier: MIT
// Diagnostics: every problem found while reading or validating, with a stable code, a
// severity, where it is in the source and which cells and time it concerns (spec 9).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "vac/types.hpp"

VAC_API_BEGIN
namespace vac {

/// Fatal: the input could not be read into a document at all. Error: the document violates
/// a MUST of the spec. Warning: legal but suspicious or lossy. Info: for the record.
enum class Severity : std::uint8_t { Fatal, Error, Warning, Info };
/// "fatal", "error", "warning" or "info".
const char* severityName(Severity s) noexcept;
/// The severity named `name` (severityName()), or nothing.
std::optional<Severity> parseSeverity(std::string_view name) noexcept;

/// The diagnostic codes of the catalogue (vac/codes.def, spec 9.3). Only the enumerator names
/// and the SCREAMING_SNAKE names (codeName()) are stable: the numeric values follow the
/// catalogue's order and may change in any release, so never store or transmit them (store
/// the name; findCode() reads it back).
enum class Code : std::uint16_t {
#define VAC_CODE(e, name, sev, clause, text) e,
#include "vac/codes.def"
#undef VAC_CODE
    Count_
};

/// Static description of a code, from the catalogue.
struct CodeInfo {
    Code code;            ///< the code
    const char* name;     ///< stable SCREAMING_SNAKE name, e.g. "DUPLICATE_ID"
    Severity severity;    ///< default severity
    const char* clause;   ///< spec clause it enforces
    const char* summary;  ///< one-line statement
};
/// The catalogue entry of a code (a Code value from this library's catalogue).
const CodeInfo& codeInfo(Code code);
/// The stable name of a code, e.g. "DUPLICATE_ID" (codeInfo(code).name).
const char* codeName(Code code);
/// Every code, in catalogue order.
const std::vector<CodeInfo>& allCodes();
/// The code named `name` (codeName()), or nothing.
std::optional<Code> findCode(std::string_view name);

inline constexpr std::uint64_t kNoOffset = ~std::uint64_t{0};

/// Where in the source: byte offset, and for XML 1-based line and column (in bytes).
/// `path` follows spec 9.2.1: an element path for XML input ("/vac/layer[0]/key-face[@id=3]/@cycles"),
/// a field path for binary input ("/layers[0]/key_faces[2]/cycles"); the validator names the
/// cell blamed as "/vac/layer[N]/TYPE[@id=ID]" whatever the encoding. Empty when unknown.
struct Location {
    std::uint64_t offset = kNoOffset;  ///< byte offset in the input, kNoOffset when unknown
    std::uint32_t line = 0;            ///< 0 = unknown
    std::uint32_t column = 0;          ///< 0 = unknown
    std::string path;                  ///< element or field path (spec 9.2.1), empty when unknown
    bool known() const { return offset != kNoOffset || line != 0; }  ///< an offset or a line is known
};

/// One problem: its code, severity, message, location, and the layer, cells and time it concerns.
struct Diagnostic {
    Code code = Code::IoError;            ///< what is wrong (the catalogue entry: codeInfo())
    Severity severity = Severity::Error;  ///< the catalogue severity unless overridden
    std::string message;                  ///< what is wrong and where, in words (valid UTF-8)
    Location location;                    ///< where in the input
    int layer = -1;                       ///< layer index, -1 when not about a layer
    std::vector<Id> cells;                ///< subject cell ids (first = the cell blamed)
    std::optional<double> time;           ///< the time it concerns, when one
    std::uint64_t count = 1;              ///< occurrences folded into this one (same code, layer, cell)
};

/// What the caller wants reported (vac-validate --ignore/--error/--warning/--max-issues).
struct DiagnosticsOptions {
    std::size_t maxIssues = 0;                         ///< distinct issues kept; 0 = no limit
    std::vector<Code> ignore;                          ///< codes not reported at all
    std::vector<std::pair<Code, Severity>> overrides;  ///< codes reported with another severity
};

/// The sink that readers and the validator report into. It applies ignore and severity
/// overrides, folds repeats of the same code on the same cell into one entry with a count,
/// and keeps at most maxIssues distinct entries (it still counts the rest).
class Diagnostics {
public:
    Diagnostics() = default;
    explicit Diagnostics(DiagnosticsOptions options);  ///< A sink with these options.

    /// Reports one issue; its severity is taken from the catalogue unless overridden. The
    /// message and the path are stored as report text (spec 9.6): bytes that are not UTF-8,
    /// and control characters, become "\xNN", so every stored diagnostic is valid UTF-8.
    void report(Code code, std::string message, Location location = {}, int layer = -1, std::vector<Id> cells = {},
                std::optional<double> time = std::nullopt);
    void add(Diagnostic d);  ///< Reports a complete diagnostic (folded, overridden and counted as report() does).

    const std::vector<Diagnostic>& items() const { return items_; }  ///< The diagnostics kept, in report order.
    /// Occurrences per severity, including folded and dropped ones.
    std::uint64_t count(Severity s) const { return counts_[static_cast<int>(s)]; }
    bool hasErrors() const {
        return count(Severity::Fatal) + count(Severity::Error) > 0;
    }                                                             ///< A Fatal or Error was reported.
    bool hasFatal() const { return count(Severity::Fatal) > 0; }  ///< A Fatal was reported.
    /// True when maxIssues cut the list short.
    bool truncated() const { return dropped_ > 0; }
    std::uint64_t dropped() const { return dropped_; }  ///< Occurrences not kept because of maxIssues.
    /// True when this code was reported (after ignore), whatever its severity.
    bool has(Code code) const;
    void clear();                                                   ///< Forgets everything reported (the options stay).
    const DiagnosticsOptions& options() const { return options_; }  ///< The options given at construction.

private:
    DiagnosticsOptions options_;
    std::vector<Diagnostic> items_;
    std::unordered_map<std::string, std::size_t> groups_;  // folding key -> item
    std::uint64_t counts_[4] = {0, 0, 0, 0};
    std::uint64_t dropped_ = 0;
    std::vector<bool> seen_;
};

}  // namespace vac
VAC_API_END
