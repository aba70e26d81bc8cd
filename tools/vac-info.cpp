// SPDX-License-Identifier: MIT
// vac-info FILE...: what a file holds — encoding, version, layers, cells per type, samples,
// animated-cycle nodes, key times — without validating it (use vac-validate for that).
#include <cstdio>
#include <string>

#include "vac/io.hpp"
#include "vac/report.hpp"
#include "vac/version.hpp"

namespace {

const char* kTypes[8] = {"key vertices",       "key open edges",       "key closed edges",       "key faces",
                         "inbetween vertices", "inbetween open edges", "inbetween closed edges", "inbetween faces"};

std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", v);
    return b;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
        std::printf(
            "usage: vac-info FILE...\n\nPrints what each .vac (or .vec) file holds. Exit 0, or 2 when a file cannot be "
            "read.\n");
        return argc < 2 ? 2 : 0;
    }
    if (std::string(argv[1]) == "--version") {
        std::printf("vac-info (libvac %s)\n", vac::libraryVersion());
        return 0;
    }
    int status = 0;
    for (int i = 1; i < argc; ++i) {
        vac::Diagnostics diags;
        vac::Format format = vac::Format::Unknown;
        vac::ReadResult r = vac::readDocumentFile(argv[i], vac::ReadOptions{}, diags, &format);
        if (!r.ok()) {
            for (const vac::Diagnostic& d : diags.items())
                std::fprintf(stderr, "%s\n", vac::formatDiagnostic(argv[i], d).c_str());
            status = 2;
            continue;
        }
        const vac::Document& doc = r.document;
        vac::Statistics s = vac::computeStatistics(doc);
        std::printf("%s\n  encoding: %s, format version %u.%u\n", argv[i], vac::formatName(format), doc.versionMajor,
                    doc.versionMinor);
        for (const vac::MetaEntry& m : doc.meta) std::printf("  meta %s: %s\n", m.key.c_str(), m.value.c_str());
        if (doc.playback)
            std::printf("  playback: %s to %s at %s fps\n", num(doc.playback->start).c_str(),
                        num(doc.playback->end).c_str(), num(doc.playback->fps).c_str());
        if (doc.canvas)
            std::printf("  canvas: %s %s, %s x %s\n", num(doc.canvas->x).c_str(), num(doc.canvas->y).c_str(),
                        num(doc.canvas->width).c_str(), num(doc.canvas->height).c_str());
        std::printf("  layers: %zu, cells: %zu\n", s.layers, doc.cellCount());
        for (int t = 0; t < 8; ++t)
            if (s.cells[t]) std::printf("    %-24s %zu\n", kTypes[t], s.cells[t]);
        std::printf("  curve samples: %zu, animated-cycle nodes: %zu\n", s.samples, s.animatedCycleNodes);
        if (s.firstTime)
            std::printf("  key times: %zu, from %s to %s\n", s.keyTimes.size(), num(*s.firstTime).c_str(),
                        num(*s.lastTime).c_str());
        std::size_t warnings = diags.count(vac::Severity::Warning) + diags.count(vac::Severity::Error);
        if (warnings) std::printf("  reading reported %zu issues (run vac-validate)\n", warnings);
    }
    return status;
}
