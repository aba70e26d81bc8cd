// SPDX-License-Identifier: MIT
// vac-convert IN OUT: reads any encoding (detected from the content) and writes the output
// encoding chosen by --to or by OUT's extension. Writes atomically; refuses to write a
// document with errors unless --force. `-d DIR IN...` converts many files into a folder;
// OUT.svg is an animated SVG of the playback.
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "vac/io.hpp"
#include "vac/report.hpp"
#include "vac/validate.hpp"
#include "vac/version.hpp"
#include "view/animated_svg.hpp"

namespace {

const char* kUsage =
    "usage: vac-convert [options] IN OUT\n"
    "       vac-convert [options] -d DIR IN...\n"
    "\n"
    "Converts between the .vac encodings (and VPaint .vec where built in). The input encoding\n"
    "is detected from the content; the output encoding comes from --to, else from OUT's\n"
    "extension (.vac = XML, .vacb = binary, .vec = VPaint), else XML. OUT.svg is an animated\n"
    "SVG that plays the playback's frames without script (SMIL; once, loop or bounce).\n"
    "With -d, every IN is written into DIR under its own name with the extension of the\n"
    "output encoding (.vac, .vacb, .vec or .svg); the exit status is the worst file's.\n"
    "\n"
    "options:\n"
    "  --to xml|binary|vec|svg  output encoding\n"
    "  -d, --output-dir DIR convert every IN into DIR\n"
    "  --compress zlib      compress the binary payload\n"
    "  --level N            zlib level 0-9\n"
    "  --time-index         binary only: write a time index, so that one frame or a time range\n"
    "                       reads without the rest (spec 10.9; not with --compress)\n"
    "  --lossy              .vec only: approximate or drop what .vec cannot hold (key times\n"
    "                       off whole frames, winding rules, meta entries, curve samples\n"
    "                       VPaint would thin, ...) instead of refusing; each loss is\n"
    "                       printed as a warning (spec A.3.2)\n"
    "  --threads N          threads validating and encoding each large layer (binary)\n"
    "                       (default 0: one per core for layers of 16384 cells or more);\n"
    "                       the output does not depend on it\n"
    "  --force              write even when the input has errors\n"
    "  --no-validate        do not run the validator before writing\n"
    "  --version, --help\n"
    "\n"
    "exit status: 0 written, 1 input has errors (nothing written), 2 unreadable input, bad\n"
    "usage, or a document the output encoding cannot hold or a write failure (nothing\n"
    "written; the message names the code, cell and value)\n";

int usage(const char* msg) {
    std::fprintf(stderr, "vac-convert: %s\n\n%s", msg, kUsage);
    return 2;
}

// The integer an option's value spells, within [lo, hi]; false when it is none.
bool integerIn(const char* s, long lo, long hi, long& n) {
    char* end = nullptr;
    n = std::strtol(s, &end, 10);
    return *s && !*end && n >= lo && n <= hi;
}

bool endsWith(const std::string& s, const char* suffix) {
    std::size_t n = std::strlen(suffix);
    return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

int convert(const std::string& in, const std::string& out, const vac::WriteOptions& wopt, bool svg, bool force,
            bool check);

}  // namespace

int main(int argc, char** argv) {
    vac::WriteOptions wopt;
    bool haveFormat = false, force = false, check = true, svg = false;
    std::string dir;
    std::vector<std::string> inputs;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        } else if (a == "--version") {
            std::printf("vac-convert (libvac %s), .vac format %d.%d\n", vac::libraryVersion(), VAC_FORMAT_VERSION_MAJOR,
                        VAC_FORMAT_VERSION_MINOR);
            return 0;
        } else if (a == "--to") {
            if (++i >= argc) return usage("--to needs a value");
            std::string v = argv[i];
            haveFormat = true;
            if (v == "xml") wopt.format = vac::Format::Xml;
            else if (v == "binary") wopt.format = vac::Format::Binary;
            else if (v == "vec") wopt.format = vac::Format::Vec;
            else if (v == "svg") svg = true;
            else return usage("--to must be xml, binary, vec or svg");
        } else if (a == "-d" || a == "--output-dir") {
            if (++i >= argc) return usage("-d needs a folder");
            dir = argv[i];
        } else if (a == "--compress") {
            if (++i >= argc || std::strcmp(argv[i], "zlib") != 0) return usage("--compress takes zlib");
            wopt.compress = true;
        } else if (a == "--level") {
            long n = 0;
            if (++i >= argc) return usage("--level needs a value");
            if (!integerIn(argv[i], 0, 9, n)) return usage("--level must be 0-9");
            wopt.level = static_cast<int>(n);
        } else if (a == "--time-index") {
            wopt.timeIndex = true;
        } else if (a == "--threads") {
            long n = 0;
            if (++i >= argc) return usage("--threads needs a value");
            if (!integerIn(argv[i], 0, 1024, n)) return usage("--threads needs an integer in 0..1024");
            wopt.threads = static_cast<unsigned>(n);
        } else if (a == "--lossy") {
            wopt.lossy = true;
        } else if (a == "--force") {
            force = true;
        } else if (a == "--no-validate") {
            check = false;
        } else if (!a.empty() && a[0] == '-') {
            return usage(("unknown option " + a).c_str());
        } else {
            inputs.push_back(a);
        }
    }
    if (dir.empty()) {
        if (inputs.size() < 2) return usage("IN and OUT are required");
        if (inputs.size() > 2) return usage("too many arguments (many files need -d DIR)");
        const std::string out = inputs[1];
        if (!haveFormat) {
            if (endsWith(out, ".vacb")) wopt.format = vac::Format::Binary;
            else if (endsWith(out, ".vec")) wopt.format = vac::Format::Vec;
            else if (endsWith(out, ".svg")) svg = true;
            else wopt.format = vac::Format::Xml;
        }
        if (wopt.compress && (svg || wopt.format != vac::Format::Binary))
            return usage("--compress applies to the binary encoding");
        if (wopt.lossy && (svg || wopt.format != vac::Format::Vec))
            return usage("--lossy applies to the .vec encoding");
        if (wopt.timeIndex && (svg || wopt.format != vac::Format::Binary || wopt.compress))
            return usage("--time-index applies to the uncompressed binary encoding");
        return convert(inputs[0], out, wopt, svg, force, check);
    }
    if (inputs.empty()) return usage("no input file");
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (wopt.compress && (svg || wopt.format != vac::Format::Binary))
        return usage("--compress applies to the binary encoding");
    if (wopt.lossy && (svg || wopt.format != vac::Format::Vec)) return usage("--lossy applies to the .vec encoding");
    if (wopt.timeIndex && (svg || wopt.format != vac::Format::Binary || wopt.compress))
        return usage("--time-index applies to the uncompressed binary encoding");
    const char* ext = svg                                  ? ".svg"
                      : wopt.format == vac::Format::Binary ? ".vacb"
                      : wopt.format == vac::Format::Vec    ? ".vec"
                                                           : ".vac";
    int status = 0;
    for (const std::string& in : inputs) {
        std::string name = in.substr(in.find_last_of("/\\") + 1);
        std::size_t dot = name.find_last_of('.');
        if (dot != std::string::npos && dot > 0) name.resize(dot);
        std::string out = dir + "/" + name + ext;
        if (out == in) {
            std::fprintf(stderr, "vac-convert: '%s' would overwrite its input; skipped\n", in.c_str());
            status = 2;
            continue;
        }
        status = std::max(status, convert(in, out, wopt, svg, force, check));
    }
    return status;
}

namespace {

int convert(const std::string& in, const std::string& out, const vac::WriteOptions& wopt, bool svg, bool force,
            bool check) {
    vac::Diagnostics diags;
    vac::ReadResult r = vac::readDocumentFile(in, vac::ReadOptions{}, diags);
    if (r.ok() && check) {
        vac::ValidateOptions vopt;
        vopt.threads = wopt.threads;  // 0: the same automatic rule
        vac::validate(r.document, vopt, diags, &r.sourceMap);
    }
    for (const vac::Diagnostic& d : diags.items())
        if (d.severity != vac::Severity::Info) std::fprintf(stderr, "%s\n", vac::formatDiagnostic(in, d).c_str());
    if (!r.ok()) return 2;
    if (diags.hasErrors() && !force) {
        std::fprintf(stderr, "vac-convert: '%s' has errors; nothing written (use --force to write anyway)\n",
                     in.c_str());
        return 1;
    }
    if (svg) {
        const vac::Document& doc = r.document;
        std::string bytes = vacview::animatedSvg(doc, vacview::buildMovie(doc, vacview::playbackTimes(doc, 1)),
                                                 vacview::playbackFps(doc), vacview::playbackMode(doc));
        if (vac::WriteResult w = vac::writeFileAtomic(out, bytes); !w) {
            std::fprintf(stderr, "vac-convert: %s\n", w.message().c_str());
            return 2;
        }
        return 0;
    }
    std::vector<std::string> lost;
    vac::WriteResult w = vac::writeDocumentFile(r.document, out, wopt, &lost);
    if (!w.ok()) {
        // Each problem with its code, cell and value (spec 7.11); '%s' is untouched.
        std::fprintf(stderr, "vac-convert: cannot write '%s':\n%s\n", out.c_str(), w.message().c_str());
        return 2;
    }
    for (const std::string& l : lost) std::fprintf(stderr, "vac-convert: warning: lost in .vec: %s\n", l.c_str());
    return 0;
}

}  // namespace
