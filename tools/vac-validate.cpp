// SPDX-License-Identifier: MIT
// vac-validate FILE...: reads each file (any encoding), checks every invariant, prints the
// issues (text, JSON, one JSON line per file, or an HTML page with pictures). Exit 0 when
// every file is valid, 1 when any has an error, 2 when a file cannot be read or the
// arguments are wrong.
#include <algorithm>
#include <atomic>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "vac/io.hpp"
#include "vac/number.hpp"
#include "vac/report.hpp"
#include "vac/validate.hpp"
#include "vac/version.hpp"
#include "view/movie.hpp"
#include "view/player.hpp"
#include "view/report_html.hpp"

namespace {

const char* kUsage =
    "usage: vac-validate [options] FILE...\n"
    "\n"
    "Reads each .vac file (XML or binary, detected from the content) or VPaint .vec file,\n"
    "checks every invariant of the .vac 1.0 specification and prints the issues found.\n"
    "\n"
    "options:\n"
    "  --format F           output format: text (default), json, jsonl (one JSON report per\n"
    "                       file, one line each, in the order of the files) or html (a page\n"
    "                       with a picture of the slice for every issue with a cell and a\n"
    "                       time, linked to a player page OUT-N.html written beside it)\n"
    "  -o, --output OUT     write the report to OUT (required for html)\n"
    "  --jobs N             check N files at once (default 1)\n"
    "  --threads N          threads checking each file (default: one per core for large\n"
    "                       files when --jobs is 1, else 1; 0 = one per core); the report\n"
    "                       is the same whatever N\n"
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

// The HTML report, and beside it a player page for each file with pictured issues.
bool writeHtml(const std::string& output, const std::vector<std::string>& files,
               const std::vector<vac::Format>& formats, const std::vector<vac::ReadResult>& results,
               const std::vector<vac::Diagnostics>& diags) {
    std::string stem = output.size() > 5 && output.compare(output.size() - 5, 5, ".html") == 0
                           ? output.substr(0, output.size() - 5)
                           : output;
    std::string base = stem.substr(stem.find_last_of("/\\") + 1);
    std::vector<vacview::ReportFile> rf(files.size());
    for (std::size_t i = 0; i < files.size(); ++i) {
        rf[i].file = files[i];
        rf[i].format = vac::formatName(formats[i]);
        rf[i].document = results[i].ok() ? &results[i].document : nullptr;
        rf[i].diagnostics = &diags[i];
        if (!vacview::wantsPictures(rf[i])) continue;
        std::string name = "-player-" + std::to_string(i + 1) + ".html";
        vacview::PlayerOptions po;
        po.title = files[i];
        const vac::Document& doc = results[i].document;
        std::string page = vacview::playerHtml(doc, vacview::buildMovie(doc, vacview::playbackTimes(doc, 1)), po);
        if (vac::WriteResult w = vac::writeFileAtomic(stem + name, page); !w) {
            std::fprintf(stderr, "vac-validate: %s\n", w.message().c_str());
            return false;
        }
        rf[i].player = base + name;
    }
    if (vac::WriteResult w = vac::writeFileAtomic(output, vacview::reportHtml(rf)); !w) {
        std::fprintf(stderr, "vac-validate: %s\n", w.message().c_str());
        return false;
    }
    return true;
}

}  // namespace

int main(int argc, char** argv) {
    vac::DiagnosticsOptions dopt;
    dopt.maxIssues = 100;
    vac::ValidateOptions vopt;
    vac::ReadOptions ropt;
    bool quiet = false;
    std::string format = "text", output;
    unsigned jobs = 1;
    bool threadsGiven = false;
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
            if (std::strcmp(v, "text") == 0 || std::strcmp(v, "json") == 0 || std::strcmp(v, "jsonl") == 0 ||
                std::strcmp(v, "html") == 0)
                format = v;
            else return usage("--format must be text, json, jsonl or html");
        } else if (a == "-o" || a == "--output") {
            const char* v = next("output");
            if (!v) return usage("-o needs a file name");
            output = v;
        } else if (a == "--jobs" || a == "-j") {
            const char* v = next("jobs");
            char* end = nullptr;
            long n = v ? std::strtol(v, &end, 10) : 0;
            if (!v || !*v || *end || n < 1 || n > 1024) return usage("--jobs needs an integer in 1..1024");
            jobs = static_cast<unsigned>(n);
        } else if (a == "--threads") {
            const char* v = next("threads");
            char* end = nullptr;
            long n = v ? std::strtol(v, &end, 10) : -1;
            if (!v || !*v || *end || n < 0 || n > 1024) return usage("--threads needs an integer in 0..1024");
            vopt.threads = static_cast<unsigned>(n);
            threadsGiven = true;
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
            vac::Severity s = a == "--error"     ? vac::Severity::Error
                              : a == "--warning" ? vac::Severity::Warning
                                                 : vac::Severity::Info;
            for (vac::Code c : list) dopt.overrides.emplace_back(c, s);
        } else if (a == "--no-geometry") {
            vopt.geometry = false;
        } else if (a == "--no-evaluated") {
            vopt.evaluated = false;
        } else if (a == "--tolerance") {
            const char* v = next("tolerance");
            if (!v) return usage("--tolerance needs a value");
            if (!vac::parseNumber(v, vopt.tolerance) || !(vopt.tolerance >= 0))
                return usage("--tolerance needs a non-negative number");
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

    if (format == "html" && output.empty()) return usage("--format html needs -o OUT.html");
    const bool json = format == "json", jsonl = format == "jsonl", html = format == "html";

    // Files are checked in parallel; reports are printed in the order of the files. Several
    // files at once already keep the cores busy, so each is then checked by one thread.
    if (!threadsGiven && jobs > 1) vopt.threads = 1;
    std::vector<vac::Diagnostics> diags(files.size(), vac::Diagnostics(dopt));
    std::vector<vac::ReadResult> results(files.size());
    std::vector<vac::Format> formats(files.size(), vac::Format::Unknown);
    std::vector<std::size_t> cellCounts(files.size(), 0);
    std::vector<vac::ValidateSummary> summaries(files.size());
    std::vector<vac::FileReport> reports(files.size());
    std::atomic<std::size_t> nextFile{0};
    auto work = [&]() {
        for (std::size_t i; (i = nextFile++) < files.size();) {
            vac::ReadResult& r = results[i];
            r = vac::readDocumentFile(files[i], ropt, diags[i], &formats[i]);
            if (r.ok()) summaries[i] = vac::validate(r.document, vopt, diags[i], &r.sourceMap);
            r.sourceMap = vac::SourceMap{};
            vac::FileReport& rep = reports[i];
            rep.file = files[i];
            rep.format = vac::formatName(formats[i]);
            rep.readable = r.ok();
            rep.diagnostics = &diags[i];
            if (r.ok()) {
                rep.statistics = vac::computeStatistics(r.document);
                cellCounts[i] = r.document.cellCount();
                if (!html) r.document = vac::Document{};  // only the HTML report draws it
            }
        }
    };
    std::vector<std::thread> pool;
    for (unsigned k = 1; k < std::min<std::size_t>(jobs, files.size()); ++k) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();

    std::FILE* out = stdout;
    if (!output.empty() && !html) {
        out = std::fopen(output.c_str(), "wb");
        if (!out) {
            std::fprintf(stderr, "vac-validate: cannot write '%s'\n", output.c_str());
            return 2;
        }
    }
    int status = 0;
    for (std::size_t i = 0; i < files.size(); ++i) {
        const vac::ReadResult& r = results[i];
        // The summary covers the reader's diagnostics too: a file the reader found errors
        // in is never "valid" (spec 9.5.1).
        const vac::ValidateSummary& summary = summaries[i];
        int fileStatus = !r.ok() || diags[i].hasFatal() ? 2 : diags[i].hasErrors() ? 1 : 0;
        status = std::max(status, fileStatus);
        if (jsonl) {
            // The JSON report of one file on one line: its line breaks are only layout
            // (strings escape theirs), so dropping them with their indentation keeps it JSON.
            std::string j = vac::reportJson({reports[i]}), line;
            for (std::size_t k = 0; k < j.size(); ++k) {
                if (j[k] != '\n') line += j[k];
                else
                    while (k + 1 < j.size() && j[k + 1] == ' ') ++k;
            }
            std::fprintf(out, "%s\n", line.c_str());
        }
        if (json || jsonl || html) continue;
        if (!quiet)
            for (const vac::Diagnostic& d : diags[i].items())
                std::fprintf(out, "%s\n", vac::formatDiagnostic(files[i], d).c_str());
        std::string name = vac::reportText(files[i]);
        if (diags[i].truncated())
            std::fprintf(out, "%s: %llu more issues not shown (--max-issues)\n", name.c_str(),
                         static_cast<unsigned long long>(diags[i].dropped()));
        unsigned long long errors = summary.errors;
        unsigned long long warnings = summary.warnings;
        if (!r.ok()) std::fprintf(out, "%s: unreadable\n", name.c_str());
        else
            std::fprintf(out, "%s: %s (%llu error%s, %llu warning%s, %zu cells)\n", name.c_str(),
                         summary.valid() ? "valid" : "invalid", errors, errors == 1 ? "" : "s", warnings,
                         warnings == 1 ? "" : "s", cellCounts[i]);
    }
    if (json) std::fputs(vac::reportJson(reports).c_str(), out);
    if (out != stdout && std::fclose(out) != 0) {
        std::fprintf(stderr, "vac-validate: cannot write '%s'\n", output.c_str());
        return 2;
    }
    if (html && !writeHtml(output, files, formats, results, diags)) return 2;
    return status;
}
