// SPDX-License-Identifier: MIT
// vac-view FILE -o OUT.html: a self-contained HTML page that plays the animation with its
// playback settings (page format: spec/viewing.md B.2). Exit 0 written, 1 some cell could
// not be drawn (invalid input; the page is written anyway), 2 unreadable input or bad usage.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <string>

#include "vac/io.hpp"
#include "vac/report.hpp"
#include "view/player.hpp"

namespace {

const char* kUsage =
    "usage: vac-view FILE -o OUT.html [options]\n"
    "\n"
    "Writes one HTML file that plays the animation: play/pause, a scrub bar, frame steps, the\n"
    "time, layer toggles, and the id and type of the cell under the pointer. Keys: space plays\n"
    "or pauses, left/right arrows step, Home/End go to the first/last frame. OUT.html#t=T\n"
    "opens at time T. Frames are the playback's (start to end at fps, once, loop or bounce);\n"
    "without playback settings, every whole time from the first to the last key time.\n"
    "The page uses no network: data, script and style are inline.\n"
    "\n"
    "options:\n"
    "  -o, --output OUT     the HTML file to write (required)\n"
    "  --subframes N        N steps per frame (default 1)\n"
    "  --precision D        digits kept after the point in coordinates, 0-3 (default 1:\n"
    "                       a tenth of a scene unit, a tenth of a pixel at scale 1)\n"
    "  --title TEXT         page title (default: the input's file name)\n"
    "  --stats              print the page's size per frame and per shape\n"
    "  --help               print this help and exit\n"
    "\n"
    "exit status: 0 written, 1 written but some cells could not be drawn (invalid input),\n"
    "             2 unreadable input, bad usage or write failure\n";

int usage(const char* msg) {
    std::fprintf(stderr, "vac-view: %s\n\n%s", msg, kUsage);
    return 2;
}

}  // namespace

int main(int argc, char** argv) {
    std::string file, out;
    vacview::PlayerOptions po;
    bool stats = false;
    int precision = 1;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        } else if (a == "-o" || a == "--output") {
            const char* v = value();
            if (!v) return usage("-o needs a file name");
            out = v;
        } else if (a == "--subframes") {
            const char* v = value();
            char* end = nullptr;
            long n = v ? std::strtol(v, &end, 10) : 0;
            if (!v || !*v || *end || n < 1 || n > 1000) return usage("--subframes needs an integer in 1..1000");
            po.subframes = static_cast<int>(n);
        } else if (a == "--precision") {
            const char* v = value();
            if (!v || std::strlen(v) != 1 || v[0] < '0' || v[0] > '3') return usage("--precision needs a digit 0-3");
            precision = v[0] - '0';
        } else if (a == "--title") {
            const char* v = value();
            if (!v) return usage("--title needs a text");
            po.title = v;
        } else if (a == "--stats") {
            stats = true;
        } else if (!a.empty() && a[0] == '-') {
            return usage(("unknown option " + a).c_str());
        } else if (file.empty()) {
            file = a;
        } else {
            return usage("only one input file");
        }
    }
    if (file.empty()) return usage("no input file");
    if (out.empty()) return usage("-o OUT.html is required");
    if (po.title.empty()) po.title = file.substr(file.find_last_of("/\\") + 1);

    vac::Diagnostics diags;
    vac::ReadResult r = vac::readDocumentFile(file, vac::ReadOptions{}, diags);
    if (!r.ok() || diags.hasFatal()) {
        for (const vac::Diagnostic& d : diags.items())
            if (d.severity != vac::Severity::Info) std::fprintf(stderr, "%s\n", vac::formatDiagnostic(file, d).c_str());
        return 2;
    }
    vacview::Movie movie =
        vacview::buildMovie(r.document, vacview::playbackTimes(r.document, po.subframes), std::pow(10.0, precision));
    vacview::PageStats st;
    std::string page = vacview::playerHtml(r.document, movie, po, &st);
    if (vac::WriteResult w = vac::writeFileAtomic(out, page); !w) {
        std::fprintf(stderr, "vac-view: %s\n", w.message().c_str());
        return 2;
    }
    if (stats) {
        double frames = st.frames ? static_cast<double>(st.frames) : 1.0;
        std::printf("%s: %zu bytes, %zu frames, %zu drawables, %zu distinct shapes\n", out.c_str(), st.pageBytes,
                    st.frames, st.drawables, st.shapes);
        std::printf(
            "  shapes %zu bytes (%.1f per shape), frame lists %zu bytes (%.1f per frame), "
            "%.1f bytes per frame in all, %.1f per drawable\n",
            st.shapeBytes, st.shapes ? static_cast<double>(st.shapeBytes) / static_cast<double>(st.shapes) : 0.0,
            st.frameBytes, static_cast<double>(st.frameBytes) / frames, static_cast<double>(st.pageBytes) / frames,
            st.drawables ? static_cast<double>(st.pageBytes) / static_cast<double>(st.drawables) : 0.0);
    }
    if (movie.skipped) {
        std::fprintf(stderr, "vac-view: %zu cells could not be drawn (the input has errors; see vac-validate)\n",
                     movie.skipped);
        return 1;
    }
    return 0;
}
