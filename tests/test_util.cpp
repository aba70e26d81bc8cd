// SPDX-License-Identifier: MIT
#include "test_util.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>

#include <gtest/gtest.h>

#include "vac/report.hpp"
#include "vac/slice.hpp"
#include "vac/validate.hpp"
#include "vac/xml.hpp"

namespace vac::test {

namespace {

// The output of a writer the test expects to succeed.
template <class Write>
std::string written(const char* what, Write write) {
    std::string out;
    WriteResult w = write(out);
    if (!w.ok()) ADD_FAILURE() << what << " refused: " << w.message();
    return out;
}

}  // namespace

std::string xmlOf(const Document& doc) {
    return written("writeXml", [&](std::string& out) { return writeXml(doc, out); });
}

std::string sliceTextOf(const Document& slice, double t) {
    return written("sliceText", [&](std::string& out) { return sliceText(slice, t, out); });
}

std::string sliceJsonOf(const Document& slice, double t) {
    return written("sliceJson", [&](std::string& out) { return sliceJson(slice, t, out); });
}

std::string svgOf(const Document& slice, const SvgOptions& options) {
    return written("renderSvg", [&](std::string& out) { return renderSvg(slice, options, out); });
}

std::string contactSheetOf(const std::vector<ContactFrame>& frames, int columns) {
    return written("renderContactSheet",
                   [&](std::string& out) { return renderContactSheet(frames, columns, SvgOptions{}, out); });
}

std::string sourcePath(const std::string& relative) { return std::string(VAC_SOURCE_DIR) + "/" + relative; }

std::string readText(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

std::vector<std::string> filesIn(const std::string& relativeDir, const std::string& extension) {
    std::vector<std::string> out;
    std::filesystem::path dir = sourcePath(relativeDir);
    if (!std::filesystem::exists(dir)) return out;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
        if (e.is_regular_file() && e.path().extension() == extension) out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

Parsed parseXml(const std::string& text) {
    Parsed p;
    p.result = readXml(std::string_view(text), ReadOptions{}, p.diags);
    return p;
}

Parsed parseAndValidate(const std::string& text) {
    Parsed p = parseXml(text);
    if (p.result.ok()) validate(p.result.document, ValidateOptions{}, p.diags, &p.result.sourceMap);
    return p;
}

std::vector<std::string> codeNames(const Diagnostics& d) {
    std::vector<std::string> v;
    for (const Diagnostic& x : d.items()) v.push_back(codeInfo(x.code).name);
    return v;
}

bool hasCode(const Diagnostics& d, Code code) {
    for (const Diagnostic& x : d.items())
        if (x.code == code) return true;
    return false;
}

std::string dump(const Diagnostics& d) {
    std::string s;
    for (const Diagnostic& x : d.items()) s += formatDiagnostic("input", x) + "\n";
    return s;
}

int run(const std::string& command, std::string* output) {
    std::string cmd = command + " 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    if (!p) return -1;
    std::array<char, 4096> buf;
    std::string out;
    std::size_t n;
    while ((n = fread(buf.data(), 1, buf.size(), p)) > 0) out.append(buf.data(), n);
    int status = pclose(p);
    if (output) *output = out;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string tool(const std::string& name) { return std::string(VAC_BINARY_DIR) + "/tools/" + name; }

}  // namespace vac::test
