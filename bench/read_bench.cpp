// SPDX-License-Identifier: MIT
// vac::readDocumentFile on the corpora: the C++ side of bench/python_read.py, which times
// vac.read() on the same files (the Python binding's overhead).
#include <benchmark/benchmark.h>

#include <cstring>
#include <filesystem>

#include "bench_util.hpp"

namespace {

void readFile(benchmark::State& state, vacbench::CorpusSpec spec) {
    std::string path = vacbench::corpusPath(spec);
    for (auto _ : state) {
        vac::Diagnostics diags;
        vac::ReadResult r = vac::readDocumentFile(path, vac::ReadOptions{}, diags);
        if (!r.ok()) state.SkipWithError("unreadable corpus");
        benchmark::DoNotOptimize(r.document.layers.data());
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) *
                            static_cast<std::int64_t>(std::filesystem::file_size(path)));
}

}  // namespace

int main(int argc, char** argv) {
    for (const vacbench::CorpusSpec& spec : vacbench::corpusSpecs())
        benchmark::RegisterBenchmark(("read_file/" + spec.name()).c_str(), readFile, spec)
            ->Unit(benchmark::kMillisecond);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    return 0;
}
