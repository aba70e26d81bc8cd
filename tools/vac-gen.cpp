// SPDX-License-Identifier: MIT
// vac-gen: writes a synthetic, valid animation of any size (include/vac/gen.hpp), the same
// bytes for the same options. Used by the tests and the benchmarks.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <optional>

#include "vac/gen.hpp"
#include "vac/io.hpp"
#include "vac/version.hpp"
#include "vac/xml.hpp"

namespace {

const char* kUsage =
    "usage: vac-gen [options] -o OUT\n"
    "\n"
    "Writes a synthetic animation that validates with zero errors: animated strokes and\n"
    "filled faces with local keyframes and topological events (grow, split, merge, cut,\n"
    "hole, shrink). The same options give the same bytes.\n"
    "\n"
    "options:\n"
    "  --strokes N       animated strokes (default 64)\n"
    "  --keys K          key times per stroke and face (default 4; 1 = a still image)\n"
    "  --samples S       samples per key curve (default 16)\n"
    "  --faces F         animated faces (default 16)\n"
    "  --events E        topological events (default 12)\n"
    "  --seed X          random seed (default 1)\n"
    "  --preset long|huge  long: units one after the other, few cells alive at once;\n"
    "                    huge: every unit alive over the same frames (default long)\n"
    "  --target-mb M     scale strokes, faces and events so the XML is about M MB (10^6 bytes)\n"
    "  --to xml|binary   output encoding (default: from OUT's extension, .vacb = binary)\n"
    "  -o OUT            output file ('-' = standard output, XML only)\n"
    "  --stats           print what was generated to standard error\n"
    "  --version, --help\n"
    "\n"
    "exit status: 0 written, 2 bad usage or write failure\n";

int usage(const std::string& msg) {
    std::fprintf(stderr, "vac-gen: %s\n\n%s", msg.c_str(), kUsage);
    return 2;
}

bool parseCount(const char* s, std::uint64_t max, std::uint64_t& out) {
    if (!s || !*s || *s == '-') return false;
    char* end = nullptr;
    unsigned long long v = std::strtoull(s, &end, 10);
    if (*end || v > max) return false;
    out = v;
    return true;
}

bool endsWith(const std::string& s, const char* suffix) {
    std::size_t n = std::strlen(suffix);
    return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

}  // namespace

int main(int argc, char** argv) {
    vac::GenOptions opt;
    vac::WriteOptions wopt;
    bool haveFormat = false, printStats = false;
    double targetMb = 0.0;
    std::string out;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        const char* value = i + 1 < argc ? argv[i + 1] : nullptr;
        std::uint64_t n = 0;
        auto count = [&](std::uint32_t& field, std::uint64_t max) {
            if (!parseCount(value, max, n)) return false;
            field = static_cast<std::uint32_t>(n);
            ++i;
            return true;
        };
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        } else if (a == "--version") {
            std::printf("vac-gen (libvac %s), .vac format %d.%d\n", vac::libraryVersion(), VAC_FORMAT_VERSION_MAJOR,
                        VAC_FORMAT_VERSION_MINOR);
            return 0;
        } else if (a == "--strokes") {
            if (!count(opt.strokes, vac::GenBounds::maxUnits)) return usage("--strokes needs a count");
        } else if (a == "--faces") {
            if (!count(opt.faces, vac::GenBounds::maxUnits)) return usage("--faces needs a count");
        } else if (a == "--keys") {
            if (!count(opt.keys, vac::GenBounds::maxKeys)) return usage("--keys needs a count");
        } else if (a == "--samples") {
            if (!count(opt.samples, vac::GenBounds::maxSamples)) return usage("--samples needs a count");
        } else if (a == "--events") {
            if (!count(opt.events, 2ull * vac::GenBounds::maxUnits)) return usage("--events needs a count");
        } else if (a == "--seed") {
            if (!parseCount(value, ~0ull, n)) return usage("--seed needs an unsigned integer");
            opt.seed = n;
            ++i;
        } else if (a == "--preset") {
            std::optional<vac::GenPreset> preset = value ? vac::parseGenPreset(value) : std::nullopt;
            if (!preset) return usage("--preset must be long or huge");
            opt.preset = *preset;
            ++i;
        } else if (a == "--target-mb") {
            if (!parseCount(value, 100000, n) || n == 0) return usage("--target-mb needs a size in MB (1-100000)");
            targetMb = static_cast<double>(n);
            ++i;
        } else if (a == "--to") {
            std::string v = value ? value : "";
            if (v == "xml") wopt.format = vac::Format::Xml;
            else if (v == "binary") wopt.format = vac::Format::Binary;
            else return usage("--to must be xml or binary");
            haveFormat = true;
            ++i;
        } else if (a == "-o") {
            if (!value) return usage("-o needs a file");
            out = value;
            ++i;
        } else if (a == "--stats") {
            printStats = true;
        } else {
            return usage("unknown argument " + a);
        }
    }
    if (out.empty()) return usage("-o OUT is required");
    if (!haveFormat && endsWith(out, ".vacb")) wopt.format = vac::Format::Binary;
    if (targetMb > 0) {
        opt = vac::scaleGenOptions(opt, static_cast<std::uint64_t>(targetMb * 1e6), [](const vac::Document& d) {
            std::string xml;
            return vac::writeXml(d, xml).ok() ? static_cast<std::uint64_t>(xml.size()) : 0;
        });
    }
    vac::GenResult gen = vac::generateDocument(opt);
    if (!gen) return usage(gen.error);
    const vac::Document& doc = gen.document;
    const vac::GenStats& stats = gen.stats;
    if (out == "-") {
        if (wopt.format != vac::Format::Xml) return usage("standard output takes XML only");
        std::string text;
        if (vac::WriteResult w = vac::writeXml(doc, text); !w) {
            std::fprintf(stderr, "vac-gen: %s\n", w.message().c_str());
            return 2;
        }
        if (std::fwrite(text.data(), 1, text.size(), stdout) != text.size()) return 2;
    } else if (vac::WriteResult w = vac::writeDocumentFile(doc, out, wopt); !w) {
        std::fprintf(stderr, "vac-gen: %s\n", w.message().c_str());
        return 2;
    }
    if (printStats) {
        std::fprintf(stderr,
                     "vac-gen: %s\nvac-gen: %llu cells, %llu local keyframes, events:", doc.meta[0].value.c_str(),
                     static_cast<unsigned long long>(stats.cells), static_cast<unsigned long long>(stats.localKeys));
        for (int e = 0; e < vac::kGenEventKinds; ++e)
            std::fprintf(stderr, " %s %u", vac::genEventName(static_cast<vac::GenEvent>(e)), stats.events[e]);
        std::fprintf(stderr, "\n");
    }
    return 0;
}
