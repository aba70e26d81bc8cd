// SPDX-License-Identifier: MIT
// Helpers shared by the unit tests.
#pragma once

#include <string>
#include <vector>

#include "vac/diagnostics.hpp"
#include "vac/document.hpp"
#include "vac/read.hpp"

namespace vac::test {

std::string sourcePath(const std::string& relative);  // path inside the source tree
std::string readText(const std::string& path);
/// Every file with this extension under a source-tree folder, sorted.
std::vector<std::string> filesIn(const std::string& relativeDir, const std::string& extension);

/// Reads XML text; the result plus the diagnostics.
struct Parsed {
    ReadResult result;
    Diagnostics diags;
};
Parsed parseXml(const std::string& text);
/// Reads, then validates.
Parsed parseAndValidate(const std::string& text);

/// Codes reported, in order, as stable names.
std::vector<std::string> codeNames(const Diagnostics& d);
bool hasCode(const Diagnostics& d, Code code);
/// All diagnostics as text lines (for failure messages).
std::string dump(const Diagnostics& d);

/// Runs a command; returns its exit status and captures stdout+stderr.
int run(const std::string& command, std::string* output = nullptr);
std::string tool(const std::string& name);  // path of a built tool

}  // namespace vac::test
