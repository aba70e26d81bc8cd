// SPDX-License-Identifier: MIT
// Helpers shared by the unit tests.
#pragma once

#include <string>
#include <vector>

#include "vac/diagnostics.hpp"
#include "vac/document.hpp"
#include "vac/read.hpp"
#include "vac/svg.hpp"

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

/// What the writers give for output the test expects to be writable: a refusal fails the
/// current test (with the writer's message) and gives "".
std::string xmlOf(const Document& doc);                                                // writeXml()
std::string sliceTextOf(const Document& slice, double t);                              // sliceText()
std::string sliceJsonOf(const Document& slice, double t);                              // sliceJson()
std::string svgOf(const Document& slice, const SvgOptions& options = {});              // renderSvg()
std::string contactSheetOf(const std::vector<ContactFrame>& frames, int columns = 6);  // renderContactSheet()

/// Runs a command; returns its exit status and captures stdout+stderr.
int run(const std::string& command, std::string* output = nullptr);
std::string tool(const std::string& name);  // path of a built tool

}  // namespace vac::test
