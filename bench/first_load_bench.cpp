// SPDX-License-Identifier: MIT
// First loads: each measurement is one fresh process (fresh memory: every page it touches is
// faulted in for the first time), with default malloc (4 KiB pages) and with
// GLIBC_TUNABLES=glibc.malloc.hugetlb=1 (transparent huge pages), alternating. Each child
// reads the file from the page cache into a new buffer and then runs one stage once:
//   mem_read       the file read plus a sum of its bytes (bare memory read)
//   parse_convert  the file read, pugixml in place, std::from_chars of every number into a
//                  fresh vector (the reference reader, cold)
//   xml_read       vac::readXmlFile (file read, parse, document model)
//   validate       vac::validate of a document read beforehand (the read is not timed; only
//                  with VAC_BENCH_FIRST_VALIDATE=1)
// It prints MB/s, cells/s, the ratio of xml_read to parse_convert under the same malloc, the
// THP/4K speed-up, and the peak RSS and document heap per XML byte and per cell.
//
//   build-rel/bench/first_load_bench [--repeat N]      (sizes: VAC_BENCH_SIZES, VAC_BENCH_LONG)
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <cstring>

#include "bench_util.hpp"
#include "vac/validate.hpp"

extern char** environ;

using namespace vacbench;

namespace {

// Process CPU time (user + system, page faults included): on a shared machine the wall
// clock also counts other processes. VAC_BENCH_REAL_TIME=1 uses the wall clock.
struct Clock {
    using time_point = double;
    static double now() {
        if (std::getenv("VAC_BENCH_REAL_TIME"))
            return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
        timespec ts;
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
        return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
    }
};
double since(double t0) { return Clock::now() - t0; }

std::vector<char> readFresh(const std::string& path) {
    std::vector<char> buf;
    if (FILE* f = std::fopen(path.c_str(), "rb")) {
        std::fseek(f, 0, SEEK_END);
        long n = std::ftell(f);
        std::fseek(f, 0, SEEK_SET);
        buf.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
        if (std::fread(buf.data(), 1, buf.size(), f) != buf.size()) buf.clear();
        std::fclose(f);
    }
    return buf;
}

// Child: runs one stage once and prints "seconds cells doc_heap_bytes peak_rss_bytes".
int child(const std::string& stage, const std::string& path) {
    double seconds = 0;
    std::uint64_t cells = 0;
    std::size_t heap = 0;
    if (stage == "validate") {
        vac::Diagnostics d;
        vac::ReadResult r = vac::readXmlFile(path, vac::ReadOptions{}, d);
        auto t0 = Clock::now();
        vac::Diagnostics diags;
        vac::ValidateSummary s = vac::validate(r.document, vac::ValidateOptions{}, diags, &r.sourceMap);
        seconds = since(t0);
        cells = r.document.cellCount();
        if (s.errors) return 3;
    } else {
        std::size_t heap0 = heapInUse();
        auto t0 = Clock::now();
        if (stage == "mem_read") {
            std::vector<char> buf = readFresh(path);
            std::uint64_t sum = 0;
            for (std::size_t i = 0; i + 8 <= buf.size(); i += 8) {
                std::uint64_t w;
                std::memcpy(&w, buf.data() + i, 8);
                sum += w;
            }
            benchmark::DoNotOptimize(sum);
            seconds = since(t0);
        } else if (stage == "parse_convert") {
            std::vector<char> buf = readFresh(path);
            pugi::xml_document dom;
            std::vector<double> numbers;
            cells = parseAndConvert(buf.data(), buf.size(), dom, numbers);
            seconds = since(t0);
        } else if (stage == "xml_read") {
            vac::Diagnostics diags;
            vac::ReadResult r = vac::readXmlFile(path, vac::ReadOptions{}, diags);
            seconds = since(t0);
            if (!r.ok()) return 3;
            cells = r.document.cellCount();
            r.sourceMap = vac::SourceMap{};
            heap = heapInUse() - heap0;
        } else {
            return 2;
        }
    }
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    std::printf("%.9f %llu %zu %ld\n", seconds, static_cast<unsigned long long>(cells), heap, ru.ru_maxrss * 1024L);
    return 0;
}

struct Result {
    double seconds = 0, cells = 0, heap = 0, rss = 0;
};

bool spawnChild(const std::string& self, const std::string& stage, const std::string& path, bool thp, Result& out) {
    std::vector<std::string> env;
    for (char** e = environ; *e; ++e)
        if (std::strncmp(*e, "GLIBC_TUNABLES=", 15) != 0) env.push_back(*e);
    if (thp) env.push_back("GLIBC_TUNABLES=glibc.malloc.hugetlb=1");
    std::vector<char*> envp;
    for (std::string& e : env) envp.push_back(e.data());
    envp.push_back(nullptr);
    std::string a0 = self, a1 = "--child", a2 = stage, a3 = path;
    char* argv[] = {a0.data(), a1.data(), a2.data(), a3.data(), nullptr};
    int fds[2];
    if (pipe(fds) != 0) return false;
    posix_spawn_file_actions_t fa;
    posix_spawn_file_actions_init(&fa);
    posix_spawn_file_actions_adddup2(&fa, fds[1], 1);
    posix_spawn_file_actions_addclose(&fa, fds[0]);
    pid_t pid;
    int rc = posix_spawn(&pid, self.c_str(), &fa, nullptr, argv, envp.data());
    posix_spawn_file_actions_destroy(&fa);
    close(fds[1]);
    if (rc != 0) {
        close(fds[0]);
        return false;
    }
    std::string text;
    if (!childOutput(fds[0], pid, text)) return false;
    return std::sscanf(text.c_str(), "%lf %lf %lf %lf", &out.seconds, &out.cells, &out.heap, &out.rss) == 4;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc == 4 && std::strcmp(argv[1], "--child") == 0) return child(argv[2], argv[3]);
    int repeat = 3;
    for (int i = 1; i < argc; ++i)
        if (std::strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) repeat = std::max(1, std::atoi(argv[++i]));
    const std::string self = "/proc/self/exe";
    char exe[4096];
    ssize_t len = readlink(self.c_str(), exe, sizeof exe - 1);
    if (len <= 0) return 1;
    exe[len] = 0;
    // validate runs in fresh processes too when asked (slow on big files: the evaluated geometry)
    std::vector<const char*> stages = {"mem_read", "parse_convert", "xml_read"};
    if (std::getenv("VAC_BENCH_FIRST_VALIDATE")) stages.push_back("validate");
    std::printf("first load, fresh process per run; medians of %d runs of %s time; MB = 10^6 bytes of XML\n", repeat,
                std::getenv("VAC_BENCH_REAL_TIME") ? "wall" : "CPU");
    std::printf("%-14s %-12s %9s %9s %8s %10s %10s %10s %12s %12s\n", "stage", "corpus", "4K MB/s", "THP MB/s",
                "THP/4K", "Mcells/s", "ratio 4K", "ratio THP", "peakRSS/B", "doc B/cell");
    for (const CorpusSpec& spec : corpusSpecs()) {
        std::string path = corpusPath(spec);
        double bytes = static_cast<double>(std::filesystem::file_size(path));
        std::map<std::string, std::vector<Result>> runs[2];  // [thp]
        for (int r = 0; r < repeat; ++r)
            for (int k = 0; k < 2; ++k) {
                bool thp = (r + k) % 2 == 1;  // alternate which goes first
                for (const char* st : stages) {
                    Result res;
                    if (spawnChild(exe, st, path, thp, res)) runs[thp][st].push_back(res);
                    else std::fprintf(stderr, "child %s %s failed\n", st, path.c_str());
                }
            }
        auto med = [&](int thp, const char* st, double Result::*field) {
            std::vector<double> v;
            for (const Result& x : runs[thp][st]) v.push_back(x.*field);
            return median(v);
        };
        for (const char* st : stages) {
            double t4 = med(0, st, &Result::seconds), th = med(1, st, &Result::seconds);
            if (t4 <= 0 || th <= 0) continue;
            double cells = std::max(med(0, "xml_read", &Result::cells), 1.0);
            bool compared = std::strcmp(st, "xml_read") == 0;
            double r4 = compared ? med(0, "parse_convert", &Result::seconds) / t4 : 0;
            double rh = compared ? med(1, "parse_convert", &Result::seconds) / th : 0;
            double rss = med(0, st, &Result::rss) / bytes;
            double heap = med(0, st, &Result::heap);
            char ratio4[16] = "", ratioh[16] = "", heapText[16] = "";
            if (compared)
                std::snprintf(ratio4, sizeof ratio4, "%.2f", r4), std::snprintf(ratioh, sizeof ratioh, "%.2f", rh);
            if (heap > 0) std::snprintf(heapText, sizeof heapText, "%.0f", heap / cells);
            std::printf("%-14s %-12s %9.1f %9.1f %8.2f %10.2f %10s %10s %12.2f %12s\n", st, spec.name().c_str(),
                        bytes / t4 / 1e6, bytes / th / 1e6, t4 / th, cells / th / 1e6, ratio4, ratioh, rss, heapText);
        }
        std::fflush(stdout);
    }
    std::printf(
        "ratio = parse_convert time / xml_read time under the same malloc (target >= 0.7);\n"
        "peakRSS/B = peak resident bytes of the process per XML byte (4K); doc B/cell = heap the document holds.\n");
    return 0;
}
