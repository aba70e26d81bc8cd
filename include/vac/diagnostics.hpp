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
const char* severityName(Severity s);
std::optional<Severity> parseSeverity(std::string_view name);

enum class Code : std::uint16_t {
#define VAC_CODE(e, name, sev, clause, text) e,
#include "vac/codes.def"
#undef VAC_CODE
    Count_
};

/// Static description of a code, from the catalogue.
struct CodeInfo {
    Code code;
    const char* name;     ///< stable SCREAMING_SNAKE name, e.g. "DUPLICATE_ID"
    Severity severity;    ///< default severity
    const char* clause;   ///< spec clause it enforces
    const char* summary;  ///< one-line statement
};
const CodeInfo& codeInfo(Code code);
const std::vector<CodeInfo>& allCodes();
std::optional<Code> findCode(std::string_view name);

inline constexpr std::uint64_t kNoOffset = ~std::uint64_t{0};

/// Where in the source: byte offset, and for XML 1-based line and column (in bytes).
/// `path` follows spec 9.2.1: an element path for XML input ("/vac/layer[0]/key-face[@id=3]/@cycles"),
/// a field path for binary input ("/layers[0]/key_faces[2]/cycles"); the validator names the
/// cell blamed as "/vac/layer[N]/TYPE[@id=ID]" whatever the encoding. Empty when unknown.
struct Location {
    std::uint64_t offset = kNoOffset;
    std::uint32_t line = 0;    ///< 0 = unknown
    std::uint32_t column = 0;  ///< 0 = unknown
    std::string path;
    bool known() const { return offset != kNoOffset || line != 0; }
};

struct Diagnostic {
    Code code = Code::IoError;
    Severity severity = Severity::Error;
    std::string message;
    Location location;
    int layer = -1;            ///< layer index, -1 when not about a layer
    std::vector<Id> cells;     ///< subject cell ids (first = the cell blamed)
    std::optional<double> time;
    std::uint64_t count = 1;   ///< occurrences folded into this one (same code, layer, cell)
};

/// What the caller wants reported (vac-validate --ignore/--error/--warning/--max-issues).
struct DiagnosticsOptions {
    std::size_t maxIssues = 0;  ///< distinct issues kept; 0 = no limit
    std::vector<Code> ignore;
    std::vector<std::pair<Code, Severity>> overrides;
};

/// The sink that readers and the validator report into. It applies ignore and severity
/// overrides, folds repeats of the same code on the same cell into one entry with a count,
/// and keeps at most maxIssues distinct entries (it still counts the rest).
class Diagnostics {
public:
    Diagnostics() = default;
    explicit Diagnostics(DiagnosticsOptions options);

    /// Reports one issue; its severity is taken from the catalogue unless overridden. The
    /// message and the path are stored as report text (spec 9.6): bytes that are not UTF-8,
    /// and control characters, become "\xNN", so every stored diagnostic is valid UTF-8.
    void report(Code code, std::string message, Location location = {}, int layer = -1,
                std::vector<Id> cells = {}, std::optional<double> time = std::nullopt);
    void add(Diagnostic d);

    const std::vector<Diagnostic>& items() const { return items_; }
    /// Occurrences per severity, including folded and dropped ones.
    std::uint64_t count(Severity s) const { return counts_[static_cast<int>(s)]; }
    bool hasErrors() const { return count(Severity::Fatal) + count(Severity::Error) > 0; }
    bool hasFatal() const { return count(Severity::Fatal) > 0; }
    /// True when maxIssues cut the list short.
    bool truncated() const { return dropped_ > 0; }
    std::uint64_t dropped() const { return dropped_; }
    /// True when this code was reported (after ignore), whatever its severity.
    bool has(Code code) const;
    void clear();
    const DiagnosticsOptions& options() const { return options_; }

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
