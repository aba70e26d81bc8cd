// SPDX-License-Identifier: MIT
// vac-svg FILE.svg... -o OUT: static SVG pictures as the key drawings of an animation
// (spec/authoring.md 13.5): one file per key time, element ids as identities, built by the
// animation builder (13.3). Exit 0 ok, 1 the drawings cannot be built into a valid VAC (or a
// warning with --strict), 2 unreadable input or bad usage.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "vac/animation.hpp"
#include "vac/io.hpp"
#include "vac/number.hpp"
#include "vac/svg_import.hpp"

namespace {

const char* kUsage =
    "usage: vac-svg [options] FILE.svg... -o OUT\n"
    "\n"
    "Reads each SVG file as one key drawing (paths, basic shapes, groups with transforms,\n"
    "stroke and fill colours) and builds the animation: key cells at every key time, and\n"
    "inbetween cells for the elements whose id is in consecutive files; strokes that appear\n"
    "grow from a point, those that disappear shrink to one. What VAC cannot hold (gradients,\n"
    "text, filters, dashes, ...) is reported on standard error. OUT is .vac (XML) or .vacb.\n"
    "\n"
    "options:\n"
    "  --times T1,T2,...  the key time of each file (default 0, 1, 2, ...)\n"
    "  --step S           key times 0, S, 2S, ...\n"
    "  --tolerance D      largest distance of flattened curves from the true ones (default 0.1)\n"
    "  --fps F            playback rate written to the document (default 24)\n"
    "  --strict           treat warnings as errors\n"
    "  --help             print this help and exit\n"
    "\n"
    "exit status: 0 ok, 1 the drawings cannot be built (or warnings with --strict),\n"
    "             2 unreadable input or bad usage\n";

int usage(const char* msg) {
    std::fprintf(stderr, "vac-svg: %s\n\n%s", msg, kUsage);
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> files;
    std::vector<double> times;
    std::string out;
    double step = 1, fps = 24;
    bool strict = false;
    vac::SvgImportOptions opt;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        } else if (a == "--times") {
            const char* v = value();
            if (!v) return usage("--times needs T1,T2,...");
            std::string s = v;
            std::size_t at = 0;
            while (true) {
                std::size_t c = s.find(',', at);
                double t = 0;
                if (!vac::parseNumber(s.substr(at, c == std::string::npos ? std::string::npos : c - at), t))
                    return usage("--times needs numbers separated by commas");
                times.push_back(t);
                if (c == std::string::npos) break;
                at = c + 1;
            }
        } else if (a == "--step") {
            const char* v = value();
            if (!v || !vac::parseNumber(v, step) || !(step > 0)) return usage("--step needs a positive number");
        } else if (a == "--tolerance") {
            const char* v = value();
            if (!v || !vac::parseNumber(v, opt.tolerance) || !(opt.tolerance >= 1e-6))
                return usage("--tolerance needs a number >= 1e-6");
        } else if (a == "--fps") {
            const char* v = value();
            if (!v || !vac::parseNumber(v, fps) || !(fps > 0)) return usage("--fps needs a positive number");
        } else if (a == "--strict") {
            strict = true;
        } else if (a == "-o" || a == "--output") {
            const char* v = value();
            if (!v) return usage("-o needs a file name");
            out = v;
        } else if (!a.empty() && a[0] == '-') {
            return usage(("unknown option " + a).c_str());
        } else {
            files.push_back(a);
        }
    }
    if (files.empty()) return usage("no input file");
    if (out.empty()) return usage("no output file (-o)");
    if (!times.empty() && times.size() != files.size()) return usage("--times must give one time per file");
    for (std::size_t k = times.size(); k < files.size(); ++k) times.push_back(static_cast<double>(k) * step);

    std::vector<vac::KeyDrawing> keys;
    vac::Document doc;
    std::size_t warnings = 0;
    for (std::size_t k = 0; k < files.size(); ++k) {
        vac::SvgImport in = vac::readSvgDrawingFile(files[k], opt);
        if (!in.ok()) {
            std::fprintf(stderr, "%s: %s\n", files[k].c_str(), in.error.c_str());
            return 2;
        }
        for (const vac::SvgWarning& w : in.warnings) {
            std::string line = vac::formatSvgWarnings({w});
            std::fprintf(stderr, "%s: warning: %s", files[k].c_str(), line.c_str());
        }
        warnings += in.warnings.size();
        if (k == 0) doc.canvas = in.canvas;
        in.drawing.time = times[k];
        keys.push_back(std::move(in.drawing));
    }
    vac::AnimationResult a = vac::buildAnimation(keys);
    if (!a.ok()) {
        for (const vac::AnimationError& e : a.errors)
            std::fprintf(stderr, "%s: %s\n", e.key < files.size() ? files[e.key].c_str() : "vac-svg",
                         vac::formatAnimationErrors({e}).c_str());
        return 1;
    }
    doc.playback = vac::Playback{times.front(), times.back(), fps, vac::PlayMode::Normal, false, {}};
    doc.meta.push_back(vac::MetaEntry{"generator", "vac-svg"});
    doc.layers.push_back(std::move(a.layer));
    vac::WriteOptions wo;
    wo.format = out.size() > 5 && out.compare(out.size() - 5, 5, ".vacb") == 0 ? vac::Format::Binary : vac::Format::Xml;
    vac::WriteResult w = vac::writeDocumentFile(doc, out, wo);
    if (!w) {
        std::fprintf(stderr, "vac-svg: %s\n", w.message().c_str());
        return 2;
    }
    return strict && warnings > 0 ? 1 : 0;
}
