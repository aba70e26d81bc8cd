// SPDX-License-Identifier: MIT
// XML read, write and validation over vac-gen documents of 1 MB to 200 MB, each next to
// its limit measured the same way on the same bytes, in one process (warm: storage is reused
// from one iteration to the next; every stage runs once untimed first, so that a one-iteration
// run at 200 MB is as warm as the many iterations at 1 MB). First loads in fresh processes:
// first_load_bench.
//
//   build-rel/bench/xml_bench --benchmark_repetitions=3 --benchmark_enable_random_interleaving=true
//
// Stages (name = stage/preset/size):
//   mem_read        sum of the file's bytes as 64-bit words (bare memory read)
//   pugixml_parse   pugixml load_buffer_inplace with the reader's flags (bare parse)
//   parse_convert   the same parse plus std::from_chars of every number (the reference reader)
//   xml_read        vac::readXml into the document model (the input copied in, untimed)
//   vec_read        vac::readVec of the same document written as VPaint .vec (lossy export,
//                   curves as they are), compared with xml_read in MB/s; also both readers on
//                   VPaint's own torus (VAC_SHARED_DIR/data/vpaint/1.6/torus.vec) when present
//   to_chars_write  the same numbers formatted with std::to_chars (the reference writer)
//   xml_write       vac::writeXml into a reused string
//   validate        vac::validate (all rules, geometry on)
//   validate_rules  the rule families without the evaluation-based geometry (spec 6.14)
//   validate_cold   vac::validate after evicting the caches (untimed), for the scaling check
// After the runs: a table of MB/s, cells/s and ratios to the limits, the targets, the heap a
// loaded document holds per cell and per XML byte, and the per-cell scaling over sizes.
#include <cmath>
#include <cstring>

#include "bench_util.hpp"
#include "validate/context.hpp"
#include "vac/validate.hpp"
#include "vac/vpaint.hpp"

using namespace vacbench;

namespace {

void setCounters(benchmark::State& state, const Corpus& c, double bytes) {
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
    state.counters["cells/s"] =
        benchmark::Counter(static_cast<double>(c.cells), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["bytes"] = bytes;
    state.counters["cells"] = static_cast<double>(c.cells);
}

void memRead(benchmark::State& state, CorpusSpec spec) {
    const Corpus& c = corpus(spec);
    for (auto _ : state) {
        const char* p = c.bytes.data();
        std::size_t n = c.bytes.size() / 8;
        std::uint64_t sum = 0;  // (the corpus is already resident: no warm-up needed)
        for (std::size_t i = 0; i < n; ++i) {
            std::uint64_t w;
            std::memcpy(&w, p + 8 * i, 8);
            sum += w;
        }
        benchmark::DoNotOptimize(sum);
    }
    setCounters(state, c, static_cast<double>(c.bytes.size()));
}

void pugixmlParse(benchmark::State& state, CorpusSpec spec) {
    const Corpus& c = corpus(spec);
    std::vector<char> buf(c.bytes.size());
    pugi::xml_document dom;
    std::memcpy(buf.data(), c.bytes.data(), buf.size());
    dom.load_buffer_inplace(buf.data(), buf.size(), vacbench::kReaderParse, pugi::encoding_utf8);  // warm-up
    for (auto _ : state) {
        state.PauseTiming();
        std::memcpy(buf.data(), c.bytes.data(), buf.size());
        state.ResumeTiming();
        auto r = dom.load_buffer_inplace(buf.data(), buf.size(), vacbench::kReaderParse, pugi::encoding_utf8);
        benchmark::DoNotOptimize(r.status);
    }
    setCounters(state, c, static_cast<double>(c.bytes.size()));
}

void parseConvert(benchmark::State& state, CorpusSpec spec) {
    const Corpus& c = corpus(spec);
    std::vector<char> buf(c.bytes.size());
    std::vector<double> numbers;
    numbers.reserve(c.numbers.size());
    pugi::xml_document dom;
    std::memcpy(buf.data(), c.bytes.data(), buf.size());
    parseAndConvert(buf.data(), buf.size(), dom, numbers);  // warm-up
    for (auto _ : state) {
        state.PauseTiming();
        std::memcpy(buf.data(), c.bytes.data(), buf.size());
        state.ResumeTiming();
        benchmark::DoNotOptimize(parseAndConvert(buf.data(), buf.size(), dom, numbers));
    }
    if (numbers.size() != c.numbers.size()) state.SkipWithError("numbers differ");
    setCounters(state, c, static_cast<double>(c.bytes.size()));
    state.counters["numbers"] = static_cast<double>(numbers.size());
}

void xmlRead(benchmark::State& state, CorpusSpec spec) {
    const Corpus& c = corpus(spec);
    std::size_t heapDoc = 0, heapMap = 0;
    {  // warm-up: the heap the timed reads reuse (a read frees into it, the next allocates from it)
        vac::Diagnostics diags;
        vac::ReadResult r = vac::readXml(std::vector<char>(c.bytes.begin(), c.bytes.end()), vac::ReadOptions{}, diags);
    }
    for (auto _ : state) {
        state.PauseTiming();
        std::vector<char> buf(c.bytes.begin(), c.bytes.end());
        vac::Diagnostics diags;
        std::size_t heap0 = heapInUse() - buf.capacity();
        state.ResumeTiming();
        vac::ReadResult r = vac::readXml(std::move(buf), vac::ReadOptions{}, diags);
        state.PauseTiming();
        if (!r.ok() || r.document.cellCount() != c.cells) state.SkipWithError("read failed");
        std::size_t withMap = heapInUse();
        r.sourceMap = vac::SourceMap{};
        heapDoc = heapInUse() - heap0;
        heapMap = withMap - heap0 - heapDoc;
        { vac::ReadResult gone = std::move(r); }  // freeing is not timed
        state.ResumeTiming();
    }
    setCounters(state, c, static_cast<double>(c.bytes.size()));
    state.counters["doc_bytes"] = static_cast<double>(heapDoc);
    state.counters["sourcemap_bytes"] = static_cast<double>(heapMap);
}

// Times `read` of `bytes` (copied in untimed; the result freed untimed), as xmlRead does.
template <class Read>
void timeRead(benchmark::State& state, const std::string& bytes, std::uint64_t cells, Read&& read) {
    {  // warm-up
        vac::Diagnostics diags;
        vac::ReadResult r = read(std::vector<char>(bytes.begin(), bytes.end()), diags);
    }
    for (auto _ : state) {
        state.PauseTiming();
        std::vector<char> buf(bytes.begin(), bytes.end());
        vac::Diagnostics diags;
        state.ResumeTiming();
        vac::ReadResult r = read(std::move(buf), diags);
        state.PauseTiming();
        if (!r.ok() || r.document.cellCount() != cells) state.SkipWithError("read failed");
        { vac::ReadResult gone = std::move(r); }
        state.ResumeTiming();
    }
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
    state.counters["bytes"] = static_cast<double>(bytes.size());
    state.counters["cells"] = static_cast<double>(cells);
}

vac::ReadResult readVecBytes(std::vector<char>&& b, vac::Diagnostics& d) {
    return vac::readVec(std::move(b), vac::ReadOptions{}, d);
}
vac::ReadResult readXmlBytes(std::vector<char>&& b, vac::Diagnostics& d) {
    return vac::readXml(std::move(b), vac::ReadOptions{}, d);
}

// The corpus document as .vec: what VPaint can hold of it (lossy), curves as they are, so
// that both readers read the same cells.
const std::string& vecBytes(const Corpus& c) {
    static std::map<std::string, std::string> cache;
    std::string& v = cache[c.spec.name()];
    if (v.empty()) {
        vac::WriteOptions o;
        o.lossy = true;
        o.densify = false;
        vac::WriteResult w = vac::writeVec(c.doc, o, v);
        if (!w.ok()) std::fprintf(stderr, "writeVec: %s\n", w.message().c_str());
    }
    return v;
}

void vecRead(benchmark::State& state, CorpusSpec spec) {
    const Corpus& c = corpus(spec);
    timeRead(state, vecBytes(c), c.cells, readVecBytes);
}

// VPaint's own file, read as .vec and (converted once, untimed) as .vac XML.
struct Torus {
    std::string vec, xml;
    std::uint64_t cells = 0;
};
const Torus& torus() {
    static Torus t = [] {
        Torus r;
        r.vec = readFile(std::string(VAC_SHARED_DIR) + "/data/vpaint/1.6/torus.vec");
        if (r.vec.empty()) return r;
        vac::Diagnostics d;
        vac::ReadResult doc = vac::readVec(std::vector<char>(r.vec.begin(), r.vec.end()), vac::ReadOptions{}, d);
        r.cells = doc.document.cellCount();
        r.xml = vacbench::xmlText(doc.document);
        return r;
    }();
    return t;
}
void torusVecRead(benchmark::State& state) { timeRead(state, torus().vec, torus().cells, readVecBytes); }
void torusXmlRead(benchmark::State& state) { timeRead(state, torus().xml, torus().cells, readXmlBytes); }

void toCharsWrite(benchmark::State& state, CorpusSpec spec) {
    const Corpus& c = corpus(spec);
    std::vector<char> buf;
    std::size_t n = writeNumbers(c.numbers, buf);  // warm-up
    for (auto _ : state) benchmark::DoNotOptimize(n = writeNumbers(c.numbers, buf));
    setCounters(state, c, static_cast<double>(c.bytes.size()));
    state.counters["out_bytes"] = static_cast<double>(n);
}

void xmlWrite(benchmark::State& state, CorpusSpec spec) {
    const Corpus& c = corpus(spec);
    std::string out;
    bool ok = vac::writeXml(c.doc, out).ok();  // warm-up
    for (auto _ : state) {
        out.clear();
        ok = vac::writeXml(c.doc, out).ok() && ok;
        benchmark::DoNotOptimize(out.data());
    }
    if (!ok || out != c.bytes) state.SkipWithError("writer output differs from the corpus");
    setCounters(state, c, static_cast<double>(c.bytes.size()));
}

// One thread: these stages are timed in CPU time, compared with the earlier serial figures
// (validate_bench compares the serial and parallel validator in wall time).
vac::ValidateOptions serialOptions() {
    vac::ValidateOptions o;
    o.threads = 1;
    return o;
}

void validateDoc(benchmark::State& state, CorpusSpec spec) {
    const Corpus& c = corpus(spec);
    auto run = [&] {
        vac::Diagnostics diags;
        return vac::validate(c.doc, serialOptions(), diags).errors;
    };
    std::uint64_t errors = run();  // warm-up
    for (auto _ : state) errors = run();
    if (errors) state.SkipWithError("the corpus has validation errors");
    setCounters(state, c, static_cast<double>(c.bytes.size()));
}

// vac::validate with the caches evicted before each run (untimed): what a document that is not
// already in cache costs. The warm stage runs a 1 MB document from cache, so its time per cell
// is not comparable with the larger sizes'; this one is (the scaling check).
void validateCold(benchmark::State& state, CorpusSpec spec) {
    const Corpus& c = corpus(spec);
    std::vector<std::uint64_t> junk((64u << 20) / 8, 1);  // 64 MB, more than this machine's cache
    std::uint64_t errors = 0, sum = 0;
    for (auto _ : state) {
        state.PauseTiming();
        for (std::size_t i = 0; i < junk.size(); i += 8) sum += junk[i]++;
        state.ResumeTiming();
        vac::Diagnostics diags;
        errors = vac::validate(c.doc, serialOptions(), diags).errors;
    }
    benchmark::DoNotOptimize(sum);
    if (errors) state.SkipWithError("the corpus has validation errors");
    setCounters(state, c, static_cast<double>(c.bytes.size()));
}

// The rule families without the evaluation-based geometry (spec 6.14).
void validateRules(benchmark::State& state, CorpusSpec spec) {
    const Corpus& c = corpus(spec);
    vac::ValidateOptions options;
    auto run = [&] {
        vac::Diagnostics diags;
        for (std::size_t i = 0; i < c.doc.layers.size(); ++i) {
            vac::detail::LayerContext ctx(c.doc, static_cast<int>(i), options, diags, nullptr);
            vac::detail::checkStructure(ctx);
            vac::detail::checkCells(ctx);
            vac::detail::checkAnimatedCycles(ctx);
            vac::detail::checkGeometry(ctx);
        }
        return diags.count(vac::Severity::Error);
    };
    std::uint64_t errors = run();  // warm-up
    for (auto _ : state) errors = run();
    if (errors) state.SkipWithError("the corpus has validation errors");
    setCounters(state, c, static_cast<double>(c.bytes.size()));
}

struct Stage {
    const char* name;
    void (*fn)(benchmark::State&, CorpusSpec);
};
const Stage kStages[] = {
    {"mem_read", memRead},           {"pugixml_parse", pugixmlParse}, {"parse_convert", parseConvert},
    {"xml_read", xmlRead},           {"vec_read", vecRead},           {"to_chars_write", toCharsWrite},
    {"xml_write", xmlWrite},         {"validate", validateDoc},       {"validate_rules", validateRules},
    {"validate_cold", validateCold},
};

const Sample* find(const std::map<std::string, Sample>& s, const std::string& stage, const CorpusSpec& spec) {
    auto it = s.find(stage + "/" + spec.name());
    return it == s.end() || it->second.seconds.empty() ? nullptr : &it->second;
}

void printSummary(const CollectingReporter& rep, const std::vector<CorpusSpec>& specs) {
    const auto& s = rep.samples();
    std::printf("\n== Summary (medians over repetitions of %s time; MB = 10^6 bytes of XML input) ==\n",
                std::getenv("VAC_BENCH_REAL_TIME") ? "wall" : "CPU");
    std::printf("%-15s %-12s %9s %10s %9s  %-16s %7s\n", "stage", "corpus", "MB/s", "Mcells/s", "ns/cell", "limit",
                "ratio");
    struct Limit {
        const char* stage;
        const char* limit;
    };
    const Limit limits[] = {
        {"mem_read", nullptr},         {"pugixml_parse", "mem_read"},  {"parse_convert", "mem_read"},
        {"xml_read", "parse_convert"}, {"to_chars_write", "mem_read"}, {"xml_write", "to_chars_write"},
        {"validate", nullptr},         {"validate_rules", nullptr},    {"validate_cold", nullptr}};
    std::map<std::string, std::vector<double>> perCell;  // stage -> ns/cell over the huge sizes
    for (const CorpusSpec& spec : specs) {
        for (const Limit& l : limits) {
            const Sample* x = find(s, l.stage, spec);
            if (!x) continue;
            double t = median(x->seconds);
            double mbs = x->bytes / t / 1e6, mcs = x->cells / t / 1e6, ns = t / x->cells * 1e9;
            if (spec.preset == vac::GenPreset::Huge) perCell[l.stage].push_back(ns);
            const Sample* y = l.limit ? find(s, l.limit, spec) : nullptr;
            if (y) {
                std::printf("%-15s %-12s %9.1f %10.2f %9.1f  %-16s %7.2f\n", l.stage, spec.name().c_str(), mbs, mcs, ns,
                            l.limit, median(y->seconds) / t);
            } else if (std::strncmp(l.stage, "validate", 8) == 0) {
                std::printf("%-15s %-12s %9.1f %10.2f %9.1f  %-16s %7.2f\n", l.stage, spec.name().c_str(), mbs, mcs, ns,
                            "5 Mcells/s", mcs / 5.0);
            } else {
                std::printf("%-15s %-12s %9.1f %10.2f %9.1f\n", l.stage, spec.name().c_str(), mbs, mcs, ns);
            }
        }
        if (const Sample* r = find(s, "xml_read", spec)) {
            double doc = r->extra.count("doc_bytes") ? r->extra.at("doc_bytes") : 0;
            double map = r->extra.count("sourcemap_bytes") ? r->extra.at("sourcemap_bytes") : 0;
            std::printf(
                "%-15s %-12s document %.0f B/cell, %.2f B per XML byte (target <= 3); source map %.0f "
                "B/cell, %.2f B per XML byte\n",
                "memory", spec.name().c_str(), doc / r->cells, doc / r->bytes, map / r->cells, map / r->bytes);
        }
    }
    std::printf("\n== .vec import against the XML reader on the same animation (MB/s of each file) ==\n");
    std::printf("%-15s %-12s %9s %10s %9s  %-16s %7s\n", "stage", "corpus", "MB/s", "Mcells/s", "ns/cell", "limit",
                "ratio");
    auto vecRow = [&](const std::string& vecName, const std::string& xmlName, const std::string& label) {
        auto v = s.find(vecName), x = s.find(xmlName);
        if (v == s.end() || x == s.end() || v->second.seconds.empty() || x->second.seconds.empty()) return;
        double tv = median(v->second.seconds), tx = median(x->second.seconds);
        double mbs = v->second.bytes / tv / 1e6, xmbs = x->second.bytes / tx / 1e6;
        std::printf("%-15s %-12s %9.1f %10.2f %9.1f  %-16s %7.2f\n", "vec_read", label.c_str(), mbs,
                    v->second.cells / tv / 1e6, tv / v->second.cells * 1e9, "xml_read MB/s", mbs / xmbs);
    };
    vecRow("vec_read/vpaint/torus", "xml_read/vpaint/torus", "vpaint/torus");
    for (const CorpusSpec& spec : specs) vecRow("vec_read/" + spec.name(), "xml_read/" + spec.name(), spec.name());

    std::printf("\n== Scaling: ns per cell over the huge sizes (max/min; flat = within noise, ~1.2) ==\n");
    for (const char* st : {"xml_read", "validate", "validate_rules", "validate_cold", "xml_write", "parse_convert"}) {
        auto it = perCell.find(st);
        if (it == perCell.end() || it->second.empty()) continue;
        auto [lo, hi] = std::minmax_element(it->second.begin(), it->second.end());
        std::printf("%-15s", st);
        for (double v : it->second) std::printf(" %8.1f", v);
        std::printf("   max/min %.2f\n", *hi / *lo);
    }
    std::printf(
        "\nTargets: xml_read ratio >= 0.70, xml_write ratio >= 0.70, validate >= 5 Mcells/s (ratio >= 1),\n"
        "document <= 3 bytes per XML byte, vec_read >= 0.70 of xml_read in MB/s.\n");
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<CorpusSpec> specs = corpusSpecs();
    for (const CorpusSpec& spec : specs) corpusPath(spec);  // generate before timing anything
    for (const CorpusSpec& spec : specs)
        for (const Stage& st : kStages) {
            auto* b = benchmark::RegisterBenchmark((std::string(st.name) + "/" + spec.name()).c_str(), st.fn, spec);
            b->Unit(benchmark::kMillisecond);
            if (std::getenv("VAC_BENCH_REAL_TIME")) b->UseRealTime();
            if (spec.mb >= 50) b->Iterations(spec.mb >= 150 ? 1 : 2);
        }
    if (!torus().vec.empty())
        for (auto [name, fn] :
             {std::pair{"xml_read/vpaint/torus", torusXmlRead}, {"vec_read/vpaint/torus", torusVecRead}}) {
            auto* b = benchmark::RegisterBenchmark(name, fn);
            b->Unit(benchmark::kMillisecond);
            if (std::getenv("VAC_BENCH_REAL_TIME")) b->UseRealTime();
        }
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
    CollectingReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    printSummary(reporter, specs);
    benchmark::Shutdown();
    return 0;
}
