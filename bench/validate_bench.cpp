// SPDX-License-Identifier: MIT
// Validation throughput (target 5 M cells/s), serial and on every core.
//
// - BM_Validate*: a large layer built in memory, one thread. Each unit is a square moving
//   over one time step: 8 key vertices, 8 key open edges, 2 key faces, 4 inbetween vertices,
//   4 inbetween open edges and an inbetween face whose animated cycle has 8 nodes.
// - validate_threads_N/CORPUS: vac::validate with N threads on the corpora of bench/README.md
//   (VAC_BENCH_SIZES, VAC_BENCH_LONG; default huge 50 and 200 MB), in wall time, N = 1 and the
//   number of cores (VAC_BENCH_THREADS="1,2" chooses). The summary gives each N against N = 1
//   from the same run (target on 2 cores: at least 1.7x).
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench_util.hpp"
#include "vac/builder.hpp"
#include "vac/validate.hpp"
#include "vac/xml.hpp"

namespace {

vac::Document squares(int units) {
    using namespace vac;
    Document doc;
    doc.layers.emplace_back();
    LayerBuilder b(doc, 0);
    for (int u = 0; u < units; ++u) {
        double x = (u % 1000) * 20.0, y = (u / 1000) * 20.0;
        Id v[2][4], e[2][4], f[2];
        for (int k = 0; k < 2; ++k) {
            double t = k, dx = k * 5.0;
            Vec2 p[4] = {{x + dx, y}, {x + dx + 10, y}, {x + dx + 10, y + 10}, {x + dx, y + 10}};
            for (int i = 0; i < 4; ++i) v[k][i] = b.keyVertex(t, p[i]);
            for (int i = 0; i < 4; ++i) {
                Vec2 a = p[i], c = p[(i + 1) % 4];
                e[k][i] = b.keyOpenEdge(t, v[k][i], v[k][(i + 1) % 4],
                                        {{a.x, a.y, 1}, {(a.x + c.x) / 2, (a.y + c.y) / 2, 1}, {c.x, c.y, 1}});
            }
            f[k] =
                b.keyFace(t, {halfedgeCycle({forward(e[k][0]), forward(e[k][1]), forward(e[k][2]), forward(e[k][3])})});
        }
        Id iv[4], ie[4];
        for (int i = 0; i < 4; ++i) iv[i] = b.inbetweenVertex(v[0][i], v[1][i]);
        for (int i = 0; i < 4; ++i)
            ie[i] = b.inbetweenOpenEdge(halfedgePath({forward(e[0][i])}), halfedgePath({forward(e[1][i])}),
                                        AnimatedVertex{{iv[i]}}, AnimatedVertex{{iv[(i + 1) % 4]}});
        AnimatedCycle cycle;
        for (std::uint32_t i = 0; i < 8; ++i) {
            AnimatedCycleNode n;
            n.label = i;
            n.cell = i % 2 == 0 ? iv[i / 2] : ie[i / 2];
            n.orientation = i % 2 == 0 ? Orientation::None : Orientation::Forward;
            n.previous = (i + 7) % 8;
            n.next = (i + 1) % 8;
            cycle.nodes.push_back(n);
        }
        b.inbetweenFace({f[0]}, {f[1]}, {cycle});
    }
    return doc;
}

void run(benchmark::State& state, bool geometry) {
    vac::Document doc = squares(static_cast<int>(state.range(0)));
    vac::ValidateOptions options;
    options.geometry = geometry;
    options.threads = 1;  // CPU time of this thread: the serial figures
    std::size_t cells = doc.cellCount();
    for (auto _ : state) {
        vac::Diagnostics d;
        vac::ValidateSummary s = vac::validate(doc, options, d);
        if (s.errors) state.SkipWithError("the generated document is invalid");
        benchmark::DoNotOptimize(s);
    }
    state.counters["cells/s"] = benchmark::Counter(static_cast<double>(cells) * static_cast<double>(state.iterations()),
                                                   benchmark::Counter::kIsRate);
    state.counters["cells"] = static_cast<double>(cells);
}
void BM_Validate(benchmark::State& state) { run(state, true); }
// Without the geometric block (static and evaluated geometry): topology, time, animated cycles.
void BM_ValidateNoGeometry(benchmark::State& state) { run(state, false); }
BENCHMARK(BM_Validate)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ValidateNoGeometry)->Arg(1000)->Arg(100000)->Unit(benchmark::kMillisecond);

// The corpora, read once and kept.
const vac::Document& corpusDocument(const vacbench::CorpusSpec& spec) {
    static std::map<std::string, std::unique_ptr<vac::Document>> cache;
    auto& slot = cache[spec.name()];
    if (!slot) {
        vac::Diagnostics d;
        slot = std::make_unique<vac::Document>(
            vac::readXmlFile(vacbench::corpusPath(spec), vac::ReadOptions{}, d).document);
    }
    return *slot;
}

void validateCorpus(benchmark::State& state, vacbench::CorpusSpec spec, unsigned threads) {
    const vac::Document& doc = corpusDocument(spec);
    vac::ValidateOptions options;
    options.threads = threads;
    auto run = [&] {
        vac::Diagnostics d;
        return vac::validate(doc, options, d).errors;
    };
    std::uint64_t errors = run();  // warm-up
    for (auto _ : state) errors = run();
    if (errors) state.SkipWithError("the corpus has validation errors");
    state.counters["cells"] = static_cast<double>(doc.cellCount());
}

std::vector<unsigned> threadCounts() {
    unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    return vacbench::envList("VAC_BENCH_THREADS", "1," + std::to_string(cores));
}

// The 1, 5 and 15 minute load averages (Linux), "?" elsewhere.
std::string loadAverage() {
    double a[3];
    std::FILE* f = std::fopen("/proc/loadavg", "r");
    bool ok = f && std::fscanf(f, "%lf %lf %lf", &a[0], &a[1], &a[2]) == 3;
    if (f) std::fclose(f);
    if (!ok) return "?";
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.2f %.2f %.2f", a[0], a[1], a[2]);
    return buf;
}

void printSummary(const vacbench::CollectingReporter& rep, const std::vector<vacbench::CorpusSpec>& specs,
                  const std::vector<unsigned>& counts, const std::string& loadBefore) {
    std::printf("\n== validate: medians of wall time; load average before %s, after %s; %u cores ==\n",
                loadBefore.c_str(), loadAverage().c_str(), std::thread::hardware_concurrency());
    // The fastest repetition too: on a shared machine it is the one least disturbed.
    std::printf("%-14s %10s %8s %10s %10s %9s %10s %9s\n", "corpus", "cells", "threads", "median ms", "Mcells/s",
                "speedup", "best ms", "speedup");
    for (const vacbench::CorpusSpec& spec : specs) {
        double serial = 0, serialBest = 0;
        for (unsigned n : counts) {
            auto it = rep.samples().find("validate_threads_" + std::to_string(n) + "/" + spec.name());
            if (it == rep.samples().end() || it->second.seconds.empty()) continue;
            double t = vacbench::median(it->second.seconds);
            double best = *std::min_element(it->second.seconds.begin(), it->second.seconds.end());
            if (n == 1) serial = t, serialBest = best;
            std::printf("%-14s %10.0f %8u %10.1f %10.2f", spec.name().c_str(), it->second.cells, n, t * 1e3,
                        it->second.cells / t / 1e6);
            if (serial > 0) std::printf(" %8.2fx %10.1f %8.2fx", serial / t, best * 1e3, serialBest / best);
            std::printf("\n");
        }
    }
    std::printf("Targets: >= 5 Mcells/s; on 2 cores >= 1.7x the serial run at 50 and 200 MB.\n");
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<vacbench::CorpusSpec> specs;
    if (!std::getenv("VAC_BENCH_SIZES") && !std::getenv("VAC_BENCH_LONG"))
        specs = {{vac::GenPreset::Huge, 50}, {vac::GenPreset::Huge, 200}};
    else specs = vacbench::corpusSpecs();
    std::vector<unsigned> counts = threadCounts();
    for (const vacbench::CorpusSpec& spec : specs) {
        vacbench::corpusPath(spec);  // generate before timing anything
        for (unsigned n : counts) {
            std::string name = "validate_threads_" + std::to_string(n) + "/" + spec.name();
            benchmark::RegisterBenchmark(name.c_str(), validateCorpus, spec, n)
                ->Unit(benchmark::kMillisecond)
                ->UseRealTime()
                ->Iterations(spec.mb >= 150 ? 2 : 4);
        }
    }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    std::string loadBefore = loadAverage();
    vacbench::CollectingReporter reporter(true);  // wall time
    benchmark::RunSpecifiedBenchmarks(&reporter);
    printSummary(reporter, specs, counts, loadBefore);
    benchmark::Shutdown();
}
