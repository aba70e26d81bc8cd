// vac-convert IN OUT: reads any encoding (detected from the content) and writes the output
// encoding chosen by --to or by OUT's extension. Writes atomically; refuses to write a
// document with errors unless --force.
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
    "usage: vac-convert [options] IN OUT\n"
    "\n"
    "Converts between the .vac encodings (and VPaint .vec where built in). The input encoding\n"
    "is detected from the content; the output encoding comes from --to, else from OUT's\n"
    "extension (.vac = XML, .vacb = binary, .vec = VPaint), else XML.\n"
    "\n"
    "options:\n"
    "  --to xml|binary|vec  output encoding\n"
    "  --compress zlib      compress the binary payload\n"
    "  --level N            zlib level 0-9\n"
    "  --lossy              .vec only: approximate or drop what .vec cannot hold (key times\n"
    "                       off whole frames, winding rules, meta entries, curve samples\n"
    "                       VPaint would thin, ...) instead of refusing; each loss is\n"
    "                       printed as a warning (spec A.3.2)\n"
    "  --force              write even when the input has errors\n"
    "  --no-validate        do not run the validator before writing\n"
    "  --version, --help\n"
    "\n"
    "exit status: 0 written, 1 input has errors (nothing written), 2 unreadable input, bad\n"
    "usage or write failure\n";

int usage(const char* msg) {
    std::fprintf(stderr, "vac-convert: %s\n\n%s", msg, kUsage);
    return 2;
}

bool endsWith(const std::string& s, const char* suffix) {
    std::size_t n = std::strlen(suffix);
    return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

}  // namespace

int main(int argc, char** argv) {
    vac::WriteOptions wopt;
    bool haveFormat = false, force = false, check = true;
    std::string in, out;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        } else if (a == "--version") {
            std::printf("vac-convert (libvac %s), .vac format %d.%d\n", vac::libraryVersion(),
                        VAC_FORMAT_VERSION_MAJOR, VAC_FORMAT_VERSION_MINOR);
            return 0;
        } else if (a == "--to") {
            if (++i >= argc) return usage("--to needs a value");
            std::string v = argv[i];
            haveFormat = true;
            if (v == "xml") wopt.format = vac::Format::Xml;
            else if (v == "binary") wopt.format = vac::Format::Binary;
            else if (v == "vec") wopt.format = vac::Format::Vec;
            else return usage("--to must be xml, binary or vec");
        } else if (a == "--compress") {
            if (++i >= argc || std::strcmp(argv[i], "zlib") != 0) return usage("--compress takes zlib");
            wopt.compress = true;
        } else if (a == "--level") {
            char* end = nullptr;
            if (++i >= argc) return usage("--level needs a value");
            long n = std::strtol(argv[i], &end, 10);
            if (!*argv[i] || *end || n < 0 || n > 9) return usage("--level must be 0-9");
            wopt.level = static_cast<int>(n);
        } else if (a == "--lossy") {
            wopt.lossy = true;
        } else if (a == "--force") {
            force = true;
        } else if (a == "--no-validate") {
            check = false;
        } else if (!a.empty() && a[0] == '-') {
            return usage(("unknown option " + a).c_str());
        } else if (in.empty()) {
            in = a;
        } else if (out.empty()) {
            out = a;
        } else {
            return usage("too many arguments");
        }
    }
    if (in.empty() || out.empty()) return usage("IN and OUT are required");
    if (!haveFormat) {
        if (endsWith(out, ".vacb")) wopt.format = vac::Format::Binary;
        else if (endsWith(out, ".vec")) wopt.format = vac::Format::Vec;
        else wopt.format = vac::Format::Xml;
    }
    if (wopt.compress && wopt.format != vac::Format::Binary) return usage("--compress applies to the binary encoding");
    if (wopt.lossy && wopt.format != vac::Format::Vec) return usage("--lossy applies to the .vec encoding");

    vac::Diagnostics diags;
    vac::ReadResult r = vac::readDocumentFile(in, vac::ReadOptions{}, diags);
    if (r.ok() && check) vac::validate(r.document, vac::ValidateOptions{}, diags, &r.sourceMap);
    for (const vac::Diagnostic& d : diags.items())
        if (d.severity != vac::Severity::Info) std::fprintf(stderr, "%s\n", vac::formatDiagnostic(in, d).c_str());
    if (!r.ok()) return 2;
    if (diags.hasErrors() && !force) {
        std::fprintf(stderr, "vac-convert: '%s' has errors; nothing written (use --force to write anyway)\n", in.c_str());
        return 1;
    }
    std::string error;
    std::vector<std::string> lost;
    if (!vac::writeDocumentFile(r.document, out, wopt, error, &lost)) {
        std::fprintf(stderr, "vac-convert: %s\n", error.c_str());
        return 2;
    }
    for (const std::string& l : lost) std::fprintf(stderr, "vac-convert: warning: lost in .vec: %s\n", l.c_str());
    return 0;
}
