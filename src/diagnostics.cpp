// SPDX-License-Identifier: MIT
#include "vac/diagnostics.hpp"

#include <algorithm>

#include "util/utf8.hpp"

namespace vac {

namespace {

const std::vector<CodeInfo>& table() {
    static const std::vector<CodeInfo> codes = {
#define VAC_CODE(e, name, sev, clause, text) {Code::e, name, Severity::sev, clause, text},
#include "vac/codes.def"
#undef VAC_CODE
    };
    return codes;
}

// Folding key: code, layer and the blamed cell; issues without a cell fold by message.
std::string groupKey(const Diagnostic& d) {
    std::string key;
    key.reserve(16);
    auto put = [&key](std::uint64_t v) {
        for (int i = 0; i < 8; ++i) key.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
    };
    put(static_cast<std::uint64_t>(d.code));
    put(static_cast<std::uint64_t>(static_cast<std::int64_t>(d.layer)));
    if (!d.cells.empty()) {
        put(d.cells.front());
    } else {
        key.push_back('\x01');
        key += d.message;
    }
    return key;
}

}  // namespace

const char* severityName(Severity s) noexcept {
    switch (s) {
        case Severity::Fatal: return "fatal";
        case Severity::Error: return "error";
        case Severity::Warning: return "warning";
        case Severity::Info: return "info";
    }
    return "?";
}

std::optional<Severity> parseSeverity(std::string_view name) noexcept {
    for (Severity s : {Severity::Fatal, Severity::Error, Severity::Warning, Severity::Info})
        if (name == severityName(s)) return s;
    return std::nullopt;
}

const CodeInfo& codeInfo(Code code) { return table()[static_cast<std::size_t>(code)]; }
const char* codeName(Code code) { return codeInfo(code).name; }
const std::vector<CodeInfo>& allCodes() { return table(); }

std::optional<Code> findCode(std::string_view name) {
    for (const CodeInfo& c : table())
        if (name == c.name) return c.code;
    return std::nullopt;
}

Diagnostics::Diagnostics(DiagnosticsOptions options) : options_(std::move(options)) {}

void Diagnostics::report(Code code, std::string message, Location location, int layer, std::vector<Id> cells,
                         std::optional<double> time) {
    Diagnostic d;
    d.code = code;
    d.severity = codeInfo(code).severity;
    d.message = std::move(message);
    d.location = std::move(location);
    d.layer = layer;
    d.cells = std::move(cells);
    d.time = time;
    add(std::move(d));
}

void Diagnostics::add(Diagnostic d) {
    if (std::find(options_.ignore.begin(), options_.ignore.end(), d.code) != options_.ignore.end()) return;
    // Messages and paths quote the input, which may hold any bytes: reports stay UTF-8.
    detail::makeReportText(d.message);
    detail::makeReportText(d.location.path);
    for (const auto& [code, sev] : options_.overrides)
        if (code == d.code && d.severity != Severity::Fatal) d.severity = sev;
    std::size_t ci = static_cast<std::size_t>(d.code);
    if (seen_.size() <= ci) seen_.resize(static_cast<std::size_t>(Code::Count_) + 1, false);
    seen_[ci] = true;
    counts_[static_cast<int>(d.severity)] += d.count;
    std::string key = groupKey(d);
    auto it = groups_.find(key);
    if (it != groups_.end()) {
        items_[it->second].count += d.count;
        return;
    }
    if (options_.maxIssues != 0 && items_.size() >= options_.maxIssues) {
        dropped_ += d.count;
        return;
    }
    groups_.emplace(std::move(key), items_.size());
    items_.push_back(std::move(d));
}

bool Diagnostics::has(Code code) const {
    std::size_t ci = static_cast<std::size_t>(code);
    return ci < seen_.size() && seen_[ci];
}

void Diagnostics::clear() {
    items_.clear();
    groups_.clear();
    std::fill(std::begin(counts_), std::end(counts_), 0);
    dropped_ = 0;
    seen_.clear();
}

}  // namespace vac
