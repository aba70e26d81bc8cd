// SPDX-License-Identifier: MIT
// vac-slice FILE --time T [-o OUT]: the time slice of a VAC (spec/evaluation.md 6.12) as
// .vac (XML, or binary for .vacb), SVG, JSON samples or canonical text (.txt); --frames
// writes one file per frame, --contact-sheet several frames side by side in one SVG.
// Exit 0 ok, 1 the input has errors (or a cell could not be evaluated), 2 unreadable input,
// bad usage, or a slice the output format cannot hold (spec 7.11).
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "vac/io.hpp"
#include "vac/number.hpp"
#include "vac/slice.hpp"
#include "vac/svg.hpp"
#include "vac/validate.hpp"

namespace {

const char* kUsage =
    "usage: vac-slice FILE (--time T | --frames A:B[:STEP] | --contact-sheet A:B[:STEP]) [-o OUT]\n"
    "\n"
    "Evaluates a VAC at time T and writes its time slice: key cells only, all at T, each\n"
    "keeping the id of the cell it comes from. The output format follows OUT's extension:\n"
    "  .vac  XML     .vacb binary     .svg  picture     .json  sampled geometry\n"
    "  .txt  canonical text (the golden-slice form)\n"
    "The JSON form is specified in spec 6.12.1 (schema: spec/slice.schema.json).\n"
    "Without -o, --time writes the XML slice to standard output.\n"
    "\n"
    "options:\n"
    "  --time T               the time to slice at\n"
    "  --frames A:B[:STEP]    times A, A+STEP, ... <= B (STEP default 1); OUT must contain a\n"
    "                         printf pattern such as out_%04d.svg (the frame number)\n"
    "  --shard I/N            with --frames: write only shard I (0 <= I < N) of N: the frame\n"
    "                         blocks I, I+N, I+2N, ... (blocks of --block frames); the N\n"
    "                         shards together write exactly the frames of the whole range\n"
    "  --block K              frames per block of --shard (default 1)\n"
    "  --contact-sheet A:B[:STEP]  those frames side by side in one SVG (OUT)\n"
    "  --columns N            frames per row of a contact sheet (default 6)\n"
    "  --ds D                 sampling step (default 2, spec 6.4)\n"
    "  --no-validate          slice even when the input has errors\n"
    "  --help                 print this help and exit\n"
    "\n"
    "exit status: 0 ok, 1 the input has errors or a cell could not be evaluated,\n"
    "             2 unreadable input, bad usage, or a slice the output format cannot\n"
    "             hold (a number that is not finite: the message names the cell)\n";

int usage(const char* msg) {
    std::fprintf(stderr, "vac-slice: %s\n\n%s", msg, kUsage);
    return 2;
}

bool parseRange(const std::string& s, double& a, double& b, double& step) {
    std::size_t c1 = s.find(':');
    if (c1 == std::string::npos) return false;
    std::size_t c2 = s.find(':', c1 + 1);
    step = 1;
    if (!vac::parseNumber(s.substr(0, c1), a)) return false;
    if (!vac::parseNumber(s.substr(c1 + 1, c2 == std::string::npos ? std::string::npos : c2 - c1 - 1), b)) return false;
    if (c2 != std::string::npos && !vac::parseNumber(s.substr(c2 + 1), step)) return false;
    return step > 0 && a <= b && (b - a) / step < 100000;
}

bool parseShard(const std::string& s, long& shard, long& shards) {
    std::size_t slash = s.find('/');
    double i = 0, n = 0;
    if (slash == std::string::npos || !vac::parseNumber(s.substr(0, slash), i) ||
        !vac::parseNumber(s.substr(slash + 1), n))
        return false;
    if (std::floor(i) != i || std::floor(n) != n || n < 1 || n > 1e6 || i < 0 || i >= n) return false;
    shard = static_cast<long>(i);
    shards = static_cast<long>(n);
    return true;
}

bool endsWith(const std::string& s, const char* suffix) {
    std::size_t n = std::strlen(suffix);
    return s.size() >= n && s.compare(s.size() - n, n, suffix) == 0;
}

// The bytes of one slice in the format OUT's extension names; a refusal (spec 7.11) names
// each cell and value.
vac::WriteResult encode(const vac::SliceResult& r, double t, const std::string& out, std::string& bytes) {
    bytes.clear();
    if (endsWith(out, ".svg")) return vac::renderSvg(r.document, vac::SvgOptions{}, bytes);
    if (endsWith(out, ".json")) return vac::sliceJson(r.document, t, bytes);
    if (endsWith(out, ".txt")) return vac::sliceText(r.document, t, bytes);
    vac::WriteOptions wo;
    wo.format = endsWith(out, ".vacb") ? vac::Format::Binary : vac::Format::Xml;
    return vac::encodeDocument(r.document, wo, bytes);
}

int refused(const std::string& target, const vac::WriteResult& w) {
    std::fprintf(stderr, "vac-slice: cannot write %s:\n%s\n", target.empty() ? "the slice" : target.c_str(),
                 w.message().c_str());
    return 2;
}

std::string frameName(const std::string& pattern, long frame) {
    std::size_t p = pattern.find('%');
    if (p == std::string::npos) return pattern;
    std::size_t q = pattern.find('d', p);
    if (q == std::string::npos) return pattern;
    std::string spec = pattern.substr(p, q - p + 1);
    char buf[64];
    std::snprintf(buf, sizeof buf, spec.c_str(), static_cast<int>(frame));
    return pattern.substr(0, p) + buf + pattern.substr(q + 1);
}

bool validPattern(const std::string& pattern) {
    std::size_t p = pattern.find('%');
    if (p == std::string::npos || pattern.find('%', p + 1) != std::string::npos) return false;
    std::size_t k = p + 1;
    if (k < pattern.size() && pattern[k] == '0') ++k;
    while (k < pattern.size() && pattern[k] >= '0' && pattern[k] <= '9') ++k;
    return k < pattern.size() && pattern[k] == 'd';
}

void reportSkipped(const vac::SliceResult& r, double t) {
    for (const vac::SliceSkip& s : r.skipped)
        std::fprintf(stderr, "vac-slice: t=%g: layer %d cell %u left out: %s\n", t, s.layer, s.cell,
                     vac::evalErrorMessage(s.error));
}

}  // namespace

int main(int argc, char** argv) {
    std::string file, out, frames, sheet;
    double time = 0;
    bool haveTime = false, check = true;
    int columns = 6;
    long shard = 0, shards = 1, block = 1;
    vac::EvalOptions eopt;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
        if (a == "--help" || a == "-h") {
            std::fputs(kUsage, stdout);
            return 0;
        } else if (a == "--time") {
            const char* v = value();
            if (!v || !vac::parseNumber(v, time)) return usage("--time needs a number");
            haveTime = true;
        } else if (a == "--frames") {
            const char* v = value();
            if (!v) return usage("--frames needs A:B[:STEP]");
            frames = v;
        } else if (a == "--shard") {
            const char* v = value();
            if (!v || !parseShard(v, shard, shards)) return usage("--shard needs I/N with 0 <= I < N");
        } else if (a == "--block") {
            const char* v = value();
            double k = 0;
            if (!v || !vac::parseNumber(v, k) || k < 1 || k > 1e6 || std::floor(k) != k)
                return usage("--block needs an integer >= 1");
            block = static_cast<long>(k);
        } else if (a == "--contact-sheet") {
            const char* v = value();
            if (!v) return usage("--contact-sheet needs A:B[:STEP]");
            sheet = v;
        } else if (a == "--columns") {
            const char* v = value();
            double c = 0;
            if (!v || !vac::parseNumber(v, c) || c < 1 || c > 1000) return usage("--columns needs a number in 1..1000");
            columns = static_cast<int>(c);
        } else if (a == "--ds") {
            const char* v = value();
            if (!v || !vac::parseNumber(v, eopt.ds) || !(eopt.ds > 0)) return usage("--ds needs a positive number");
        } else if (a == "-o" || a == "--output") {
            const char* v = value();
            if (!v) return usage("-o needs a file name");
            out = v;
        } else if (a == "--no-validate") {
            check = false;
        } else if (!a.empty() && a[0] == '-') {
            return usage(("unknown option " + a).c_str());
        } else if (file.empty()) {
            file = a;
        } else {
            return usage("only one input file");
        }
    }
    if (file.empty()) return usage("no input file");
    int modes = (haveTime ? 1 : 0) + (frames.empty() ? 0 : 1) + (sheet.empty() ? 0 : 1);
    if (modes != 1) return usage("give exactly one of --time, --frames, --contact-sheet");
    double a = 0, b = 0, step = 1;
    if (!frames.empty() && !parseRange(frames, a, b, step))
        return usage("--frames needs A:B[:STEP] with A <= B, STEP > 0");
    if (!sheet.empty() && !parseRange(sheet, a, b, step))
        return usage("--contact-sheet needs A:B[:STEP] with A <= B, STEP > 0");
    if (shards > 1 && frames.empty()) return usage("--shard applies to --frames");
    if (!frames.empty() && !validPattern(out)) return usage("--frames needs -o with one %d pattern, e.g. out_%04d.svg");
    if (!sheet.empty() && !endsWith(out, ".svg")) return usage("--contact-sheet needs -o FILE.svg");

    vac::Diagnostics diags(vac::DiagnosticsOptions{});
    vac::ReadResult r = vac::readDocumentFile(file, vac::ReadOptions{}, diags);
    if (!r.ok() || diags.hasFatal()) {
        for (const vac::Diagnostic& d : diags.items())
            std::fprintf(stderr, "%s: %s\n", file.c_str(), d.message.c_str());
        return 2;
    }
    int status = 0;
    if (check) {
        if (!vac::validate(r.document, vac::ValidateOptions{}, diags, &r.sourceMap).valid()) {
            for (const vac::Diagnostic& d : diags.items())
                if (d.severity == vac::Severity::Error)
                    std::fprintf(stderr, "%s: %s\n", file.c_str(), d.message.c_str());
            std::fprintf(stderr, "vac-slice: %s has errors; nothing written (--no-validate to slice anyway)\n",
                         file.c_str());
            return 1;
        }
    }
    vac::DocumentEvaluator ev(r.document, eopt);
    std::vector<double> times;
    if (haveTime) times.push_back(time);
    else
        for (long k = 0;; ++k) {
            double t = a + static_cast<double>(k) * step;
            if (t > b + 1e-9 * step) break;
            times.push_back(t);
        }

    if (!sheet.empty()) {
        std::vector<vac::SliceResult> slices;
        slices.reserve(times.size());
        std::vector<vac::ContactFrame> cf;
        for (double t : times) {
            slices.push_back(ev.slice(t));
            reportSkipped(slices.back(), t);
            if (!slices.back().ok()) status = 1;
        }
        for (std::size_t k = 0; k < times.size(); ++k) cf.push_back(vac::ContactFrame{&slices[k].document, times[k]});
        std::string bytes;
        vac::WriteResult w = vac::renderContactSheet(cf, columns, vac::SvgOptions{}, bytes);
        if (!w.ok()) return refused(out, w);
        if (w = vac::writeFileAtomic(out, bytes); !w) {
            std::fprintf(stderr, "vac-slice: %s\n", w.message().c_str());
            return 2;
        }
        return status;
    }
    // Frames are named by their time when the times are whole numbers, else by their rank.
    bool wholeTimes = std::floor(a) == a && std::floor(step) == step;
    for (std::size_t k = 0; k < times.size(); ++k) {
        if ((static_cast<long>(k) / block) % shards != shard) continue;
        double t = times[k];
        vac::SliceResult s = ev.slice(t);
        reportSkipped(s, t);
        if (!s.ok()) status = 1;
        std::string bytes;
        std::string target = frames.empty() ? out : frameName(out, wholeTimes ? std::lround(t) : static_cast<long>(k));
        vac::WriteResult w = encode(s, t, target.empty() ? std::string(".vac") : target, bytes);
        if (!w.ok()) return refused(target, w);
        if (target.empty()) {
            std::fwrite(bytes.data(), 1, bytes.size(), stdout);
        } else if (w = vac::writeFileAtomic(target, bytes); !w) {
            std::fprintf(stderr, "vac-slice: %s\n", w.message().c_str());
            return 2;
        }
    }
    return status;
}
