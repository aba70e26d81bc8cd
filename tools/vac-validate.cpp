// vac-validate FILE...: reads each file (any encoding), checks every invariant, prints the
// issues. Exit 0 when every file is valid, 1 when any has an error, 2 when a file cannot be
// read or the arguments are wrong.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "vac/io.hpp"
#include "vac/report.hpp"
#include "vac/validate.hpp"
#include "vac/version.hpp"

namespace {

const char* kUsage =
    "usage: vac-validate [options] FILE...\n"
    "\n"
    "Reads each .vac file (XML or binary, detected from the content) or VPaint .vec file,\n"
    "checks every invariant of the .vac 1.0 specification and prints the issues found.\n"
    "\n"
    "options:\n"
    "  --format text|json   output format (default text)\n"
    "  --max-issues N       keep at most N distinct issues per file (default 100; 0 = all)\n"
    "  --ignore CODE[,..]   do not report these codes\n"
    "  --error CODE[,..]    report these codes as errors\n"
    "  --warning CODE[,..]  report these codes as warnings\n"
    "  --info CODE[,..]     report these codes as info\n"
    "  --no-geometry        skip the geometric invariants\n"
    "  --no-evaluated       skip the geometric checks that evaluate inbetween cells over\n"
    "                       time (spec 6.14), the slowest tier\n"
    "  --tolerance T        relative geometric tolerance (default 1e-3, spec 5.3)\n"
    "  --limit NAME=N       lower or raise a reader limit (spec 8.1): bytes, layers, cells,\n"
    "                       samples, cycle-length, nodes, depth, string, compression-ratio\n"
    "  --quiet              print only the summary lines\n"
    "  --list-codes         print the catalogue of issue codes and exit\n"
    "  --version            print the library and format versions and exit\n"
    "  --help               print this help and exit\n"
    "\n"
    "exit status: 0 all files valid, 1 some file has errors, 2 unreadable file or bad usage\n";

int usage(const char* msg) {
    std::fprintf(stderr, "vac-validate: %s\n\n%s", msg, kUsage);
    return 2;
}

bool codes(const char* list, std::vector<vac::Code>& out) {
    std::string s(list);
    std::size_t start = 0;
    while (start <= s.size()) {
        std::size_t comma = s.find(',', start);
        std::string name = s.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        auto c = vac::findCode(name);
        if (!c) {
            std::fprintf(stderr, "vac-validate: unknown issue code '%s' (see --list-codes)\n", name.c_str());
            return false;
        }
        out.push_back(*c);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return true;
}

// --limit NAME=N: the names are those of conformance/README.md (spec 8.1's table).
bool setLimit(const char* arg, vac::Limits& limits) {
    std::string s(arg);
    std::size_t eq = s.find('=');
    if (eq == std::string::npos) return false;
    std::string name = s.substr(0, eq), value = s.substr(eq + 1);
    char* end = nullptr;
    unsigned long long n = std::strtoull(value.c_str(), &end, 10);
    if (value.empty() || *end || value[0] == '-') return false;
    if (name == "bytes") limits.maxBytes = n;
    else if (name == "layers" && n <= UINT32_MAX) limits.maxLayers = static_cast<std::uint32_t>(n);
    else if (name == "cells") limits.maxCells = n;
    else if (name == "samples") limits.maxSamplesPerCurve = n;
    else if (name == "cycle-length") limits.maxListLength = n;
    else if (name == "nodes") limits.maxNodesPerCycle = n;
    else if (name == "depth" && n <= UINT32_MAX) limits.maxDepth = static_cast<std::uint32_t>(n);
    else if (name == "string") limits.maxStringBytes = n;
    else if (name == "compression-ratio") limits.maxCompressionRatio = n;
    else return false;
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    vac::DiagnosticsOptions dopt;
    dopt.maxIssues = 100;
    vac::ValidateOptions vopt;
    vac::ReadOptions ropt;
    bool json = false, quiet = false;
    std::vector<std::string> files;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto next = [&](const char* what) -> const char* {
            if (i + 1 >= argc) return nullptr;
            (void)what;
            return argv[++i];
        };
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        } else if (a == "--version") {
            std::printf("vac-validate (libvac %s), .vac format %d.%d\n", vac::libraryVersion(),
                        VAC_FORMAT_VERSION_MAJOR, VAC_FORMAT_VERSION_MINOR);
            return 0;
        } else if (a == "--list-codes") {
            for (const vac::CodeInfo& c : vac::allCodes())
                std::printf("%-30s %-8s %-6s %s\n", c.name, vac::severityName(c.severity), c.clause, c.summary);
            return 0;
        } else if (a == "--format") {
            const char* v = next("format");
            if (!v) return usage("--format needs a value");
            if (std::strcmp(v, "json") == 0) json = true;
            else if (std::strcmp(v, "text") == 0) json = false;
            else return usage("--format must be text or json");
        } else if (a == "--max-issues") {
            const char* v = next("max-issues");
            char* end = nullptr;
            if (!v) return usage("--max-issues needs a value");
            unsigned long long n = std::strtoull(v, &end, 10);
            if (!*v || *end) return usage("--max-issues needs a non-negative integer");
            dopt.maxIssues = static_cast<std::size_t>(n);
        } else if (a == "--ignore") {
            const char* v = next("ignore");
            if (!v) return usage("--ignore needs a code");
            if (!codes(v, dopt.ignore)) return 2;
        } else if (a == "--error" || a == "--warning" || a == "--info") {
            const char* v = next("severity");
            if (!v) return usage("a severity override needs a code");
            std::vector<vac::Code> list;
            if (!codes(v, list)) return 2;
            vac::Severity s = a == "--error" ? vac::Severity::Error
                              : a == "--warning" ? vac::Severity::Warning : vac::Severity::Info;
            for (vac::Code c : list) dopt.overrides.emplace_back(c, s);
        } else if (a == "--no-geometry") {
            vopt.geometry = false;
        } else if (a == "--no-evaluated") {
            vopt.evaluated = false;
        } else if (a == "--tolerance") {
            const char* v = next("tolerance");
            char* end = nullptr;
            if (!v) return usage("--tolerance needs a value");
            vopt.tolerance = std::strtod(v, &end);
            if (!*v || *end || !(vopt.tolerance >= 0)) return usage("--tolerance needs a non-negative number");
        } else if (a == "--limit") {
            const char* v = next("limit");
            if (!v) return usage("--limit needs NAME=N");
            if (!setLimit(v, ropt.limits)) return usage((std::string("bad limit '") + v + "'").c_str());
        } else if (a == "--quiet" || a == "-q") {
            quiet = true;
        } else if (a == "--") {
            for (++i; i < argc; ++i) files.push_back(argv[i]);
        } else if (!a.empty() && a[0] == '-' && a != "-") {
            return usage(("unknown option " + a).c_str());
        } else {
            files.push_back(a);
        }
    }
    if (files.empty()) return usage("no input file");

    int status = 0;
    std::vector<vac::Diagnostics> diags(files.size(), vac::Diagnostics(dopt));
    std::vector<vac::FileReport> reports;
    for (std::size_t i = 0; i < files.size(); ++i) {
        vac::Format format = vac::Format::Unknown;
        vac::ReadResult r = vac::readDocumentFile(files[i], ropt, diags[i], &format);
        // The summary covers the reader's diagnostics too: a file the reader found errors
        // in is never "valid" (spec 9.5.1).
        vac::ValidateSummary summary;
        if (r.ok()) summary = vac::validate(r.document, vopt, diags[i], &r.sourceMap);
        int fileStatus = !r.ok() || diags[i].hasFatal() ? 2 : diags[i].hasErrors() ? 1 : 0;
        status = std::max(status, fileStatus);
        vac::FileReport rep;
        rep.file = files[i];
        rep.format = vac::formatName(format);
        rep.readable = r.ok();
        rep.diagnostics = &diags[i];
        if (r.ok()) rep.statistics = vac::computeStatistics(r.document);
        reports.push_back(rep);
        if (json) continue;
        if (!quiet)
            for (const vac::Diagnostic& d : diags[i].items())
                std::printf("%s\n", vac::formatDiagnostic(files[i], d).c_str());
        std::string name = vac::reportText(files[i]);
        if (diags[i].truncated())
            std::printf("%s: %llu more issues not shown (--max-issues)\n", name.c_str(),
                        static_cast<unsigned long long>(diags[i].dropped()));
        unsigned long long errors = summary.errors;
        unsigned long long warnings = summary.warnings;
        if (!r.ok())
            std::printf("%s: unreadable\n", name.c_str());
        else
            std::printf("%s: %s (%llu error%s, %llu warning%s, %zu cells)\n", name.c_str(),
                        summary.valid() ? "valid" : "invalid", errors, errors == 1 ? "" : "s", warnings,
                        warnings == 1 ? "" : "s", r.document.cellCount());
    }
    if (json) std::fputs(vac::reportJson(reports).c_str(), stdout);
    return status;
}
