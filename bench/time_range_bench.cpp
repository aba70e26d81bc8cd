// SPDX-License-Identifier: MIT
// One frame of a long animation (spec 10.9): open + slice through the time index against
// reading the whole file and slicing it, from XML and from binary without an index. Corpora:
// `vac-gen --preset long` documents of about N MB of XML (VAC_BENCH_LONG_SIZES, default
// "1,50,200"; cached in VAC_BENCH_DIR as by the other benches), each also written as binary
// with and without an index. Every measurement is one fresh process (fork), timed in process
// CPU time (page faults included), the median of VAC_BENCH_REPEAT runs (default 5); the peak
// resident memory is the process's. The slice is taken between two key times in the middle of
// the animation, and checked equal to the slice of the whole document.
//
//   build/bench/time_range_bench
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <ctime>

#include "bench_util.hpp"
#include "vac/binary.hpp"
#include "vac/binary_index.hpp"
#include "vac/query.hpp"
#include "vac/slice.hpp"

using namespace vacbench;

namespace {

double cpuNow() {
    timespec ts;
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Run {
    double seconds = 0, rss = 0, cells = 0;
};

// Runs f in a fresh process; f returns the cells it decoded (< 0: failure).
template <class F>
bool inChild(F&& f, Run& out) {
    int fds[2];
    if (pipe(fds) != 0) return false;
    std::fflush(stdout);
    const pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        const double t0 = cpuNow();
        const double cells = f();
        const double seconds = cpuNow() - t0;
        struct rusage ru;
        getrusage(RUSAGE_SELF, &ru);
        char line[128];
        const int n = std::snprintf(line, sizeof line, "%.9f %ld %.0f\n", seconds, ru.ru_maxrss * 1024L, cells);
        if (write(fds[1], line, static_cast<std::size_t>(n)) != n) _exit(2);
        _exit(cells < 0 ? 1 : 0);
    }
    close(fds[1]);
    std::string text;
    if (!childOutput(fds[0], pid, text)) return false;
    return std::sscanf(text.c_str(), "%lf %lf %lf", &out.seconds, &out.rss, &out.cells) == 3;
}

// The machine's 1-minute load average (the figures of a shared machine need it); -1 if unknown.
double loadAverage() {
    double load = -1;
    if (FILE* f = std::fopen("/proc/loadavg", "r")) {
        if (std::fscanf(f, "%lf", &load) != 1) load = -1;
        std::fclose(f);
    }
    return load;
}

double sliceOf(const vac::ReadResult& r, double t) {
    if (!r.ok()) return -1;
    vac::SliceResult s = vac::slice(r.document, t);
    benchmark::DoNotOptimize(s.document.layers.data());
    return static_cast<double>(r.document.cellCount());
}

double fullRead(const std::string& path, double t) {
    vac::Diagnostics d;
    return sliceOf(vac::readDocumentFile(path, vac::ReadOptions{}, d), t);
}

double rangeRead(const std::string& path, double t, bool slice) {
    vac::Diagnostics d;
    auto reader = vac::BinaryRangeReader::open(path, vac::ReadOptions{}, d);
    if (!reader || !reader->indexed()) return -1;
    if (!slice) return 0;
    vac::ReadResult r = reader->readRange(t, t, d);
    return sliceOf(r, t);
}

// Writes the two binary files next to the XML corpus; prints the slice time chosen and
// whether the range slice equals the whole slice.
bool prepare(const std::string& xml, const std::string& plain, const std::string& indexed, double& t) {
    int fds[2];
    if (pipe(fds) != 0) return false;
    std::fflush(stdout);
    const pid_t pid = fork();
    if (pid == 0) {
        close(fds[0]);
        vac::Diagnostics d;
        vac::ReadResult r = vac::readDocumentFile(xml, vac::ReadOptions{}, d);
        if (!r.ok()) _exit(1);
        std::vector<double> keys = vac::keyTimes(r.document.layers[0]);
        if (keys.size() < 2) _exit(1);
        const double at = (keys[keys.size() / 2] + keys[keys.size() / 2 + 1]) / 2;
        std::string out;
        vac::WriteOptions o;
        if (!std::filesystem::exists(plain) &&
            (!vac::writeBinary(r.document, o, out).ok() || !vac::writeFileAtomic(plain, out).ok()))
            _exit(1);
        o.timeIndex = true;
        if (!std::filesystem::exists(indexed) &&
            (!vac::writeBinary(r.document, o, out).ok() || !vac::writeFileAtomic(indexed, out).ok()))
            _exit(1);
        auto reader = vac::BinaryRangeReader::open(indexed, vac::ReadOptions{}, d);
        vac::SliceResult part;
        std::string partText, wholeText;
        const bool same = reader && reader->sliceAt(at, part, d) && vac::sliceText(part.document, at, partText).ok() &&
                          vac::sliceText(vac::slice(r.document, at).document, at, wholeText).ok() &&
                          partText == wholeText;
        char line[64];
        const int n = std::snprintf(line, sizeof line, "%.17g %d\n", at, same ? 1 : 0);
        if (write(fds[1], line, static_cast<std::size_t>(n)) != n) _exit(2);
        _exit(0);
    }
    close(fds[1]);
    char buf[128] = {};
    const ssize_t n = read(fds[0], buf, sizeof buf - 1);
    close(fds[0]);
    int status = 0;
    waitpid(pid, &status, 0);
    int same = 0;
    if (n <= 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0 || std::sscanf(buf, "%lf %d", &t, &same) != 2)
        return false;
    if (!same) std::fprintf(stderr, "the range slice differs from the whole slice at %g\n", t);
    return same == 1;
}

}  // namespace

int main() {
    std::vector<unsigned> sizes;
    {
        std::string s = std::getenv("VAC_BENCH_LONG_SIZES") ? std::getenv("VAC_BENCH_LONG_SIZES") : "1,50,200";
        for (std::size_t i = 0; i < s.size();) {
            std::size_t j = s.find(',', i);
            if (j == std::string::npos) j = s.size();
            if (j > i) sizes.push_back(static_cast<unsigned>(std::strtoul(s.substr(i, j - i).c_str(), nullptr, 10)));
            i = j + 1;
        }
    }
    const int repeat = std::getenv("VAC_BENCH_REPEAT") ? std::max(1, std::atoi(std::getenv("VAC_BENCH_REPEAT"))) : 5;
    std::printf("one frame of a long animation; fresh process per run, median of %d, process CPU time\n", repeat);
    std::printf("%-10s %10s %10s %9s | %10s %10s %9s %9s | %8s %8s | %9s %9s %9s | %9s %9s | %5s\n", "corpus", "XML MB",
                "bin MB", "cells", "XML ms", "bin ms", "open ms", "range ms", "vs XML", "vs bin", "XML RSS", "bin RSS",
                "range RSS", "range cells", "open RSS", "load");
    for (unsigned mb : sizes) {
        const CorpusSpec spec{vac::GenPreset::Long, mb};
        Run generated;  // in a child, so that this process stays small for the ones it forks
        if (!inChild([&] { return corpusPath(spec).empty() ? -1.0 : 0.0; }, generated)) return 1;
        const std::string xml = corpusPath(spec);
        const std::string stem = xml.substr(0, xml.size() - 4);
        const std::string plain = stem + ".vacb", indexed = stem + "-indexed.vacb";
        double t = 0;
        if (!prepare(xml, plain, indexed, t)) {
            std::fprintf(stderr, "cannot prepare %s\n", spec.name().c_str());
            return 1;
        }
        std::vector<double> v[4], rss[4], cells[4];
        for (int r = 0; r < repeat; ++r) {
            Run s;
            const std::function<double()> stages[4] = {
                [&] { return fullRead(xml, t); }, [&] { return fullRead(plain, t); },
                [&] { return rangeRead(indexed, t, false); }, [&] { return rangeRead(indexed, t, true); }};
            for (int k = 0; k < 4; ++k) {
                if (!inChild(stages[k], s)) {
                    std::fprintf(stderr, "stage %d failed on %s\n", k, spec.name().c_str());
                    return 1;
                }
                v[k].push_back(s.seconds);
                rss[k].push_back(s.rss);
                cells[k].push_back(s.cells);
            }
        }
        const double x = median(v[0]), b = median(v[1]), o = median(v[2]), g = median(v[3]);
        std::printf(
            "%-10s %10.1f %10.1f %9.0f | %10.2f %10.2f %9.3f %9.3f | %8.0f %8.0f | %8.0fM %8.0fM %8.1fM | %9.0f "
            "%8.1fM | %5.2f\n",
            spec.name().c_str(), static_cast<double>(std::filesystem::file_size(xml)) / 1e6,
            static_cast<double>(std::filesystem::file_size(indexed)) / 1e6, median(cells[0]), x * 1e3, b * 1e3, o * 1e3,
            g * 1e3, x / g, b / g, median(rss[0]) / 1e6, median(rss[1]) / 1e6, median(rss[3]) / 1e6, median(cells[3]),
            median(rss[2]) / 1e6, loadAverage());
        std::fflush(stdout);
    }
    std::printf(
        "XML ms, bin ms: read the whole file + slice; open ms: open the indexed file (header + index);\n"
        "range ms: open + slice one frame; vs XML, vs bin: their time / range ms; RSS: peak resident bytes;\n"
        "range cells: cells the frame decoded (cells: of the whole document); load: 1-minute load average.\n");
    return 0;
}
