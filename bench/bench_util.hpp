// SPDX-License-Identifier: MIT
// Shared by the benchmarks: generated corpora (cached on disk), the reference limits measured
// on the same bytes (bare memory read, bare pugixml parse, parse + std::from_chars of every
// number, a bare std::to_chars writer of the same numbers), heap measurement, and a reporter
// that prints each stage as a ratio to its limit. Header-only: every bench/*_bench.cpp is
// its own program.
#pragma once

#include <malloc.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <pugixml.hpp>

#include "vac/gen.hpp"
#include "vac/io.hpp"
#include "vac/xml.hpp"

namespace vacbench {

// ---------------------------------------------------------------------------------------
// Corpora: vac-gen documents of a given XML size, generated once into VAC_BENCH_DIR
// (default /tmp/vac-bench) and reused by later runs.

struct CorpusSpec {
    vac::GenPreset preset = vac::GenPreset::Huge;
    unsigned mb = 1;  ///< about mb * 10^6 bytes of XML
    std::string name() const { return std::string(vac::genPresetName(preset)) + "/" + std::to_string(mb) + "MB"; }
};

/// The comma-separated numbers of environment variable `env`, or of `def` when it is unset.
inline std::vector<unsigned> envList(const char* env, const std::string& def) {
    std::vector<unsigned> v;
    std::string s = std::getenv(env) ? std::getenv(env) : def;
    for (std::size_t i = 0; i < s.size();) {
        std::size_t j = s.find(',', i);
        if (j == std::string::npos) j = s.size();
        if (j > i) v.push_back(static_cast<unsigned>(std::strtoul(s.substr(i, j - i).c_str(), nullptr, 10)));
        i = j + 1;
    }
    return v;
}

/// The sizes to run: VAC_BENCH_SIZES="1,8,50,200" (huge preset) plus VAC_BENCH_LONG="50"
/// (long preset); these are the defaults.
inline std::vector<CorpusSpec> corpusSpecs() {
    std::vector<CorpusSpec> out;
    for (unsigned mb : envList("VAC_BENCH_SIZES", "1,8,50,200"))
        if (mb) out.push_back({vac::GenPreset::Huge, mb});
    for (unsigned mb : envList("VAC_BENCH_LONG", "50"))
        if (mb) out.push_back({vac::GenPreset::Long, mb});
    return out;
}

inline std::string cacheDir() {
    const char* d = std::getenv("VAC_BENCH_DIR");
    return d && *d ? d : "/tmp/vac-bench";
}

inline std::string readFile(const std::string& path) {
    std::string s;
    if (FILE* f = std::fopen(path.c_str(), "rb")) {
        std::fseek(f, 0, SEEK_END);
        long n = std::ftell(f);
        std::fseek(f, 0, SEEK_SET);
        if (n > 0) {
            s.resize(static_cast<std::size_t>(n));
            if (std::fread(&s[0], 1, s.size(), f) != s.size()) s.clear();
        }
        std::fclose(f);
    }
    return s;
}

/// The canonical XML of a document the benchmark made (generated documents are writable):
/// exits when the writer refuses it, so that no figure is measured on an empty output.
inline std::string xmlText(const vac::Document& doc) {
    std::string out;
    if (vac::WriteResult w = vac::writeXml(doc, out); !w) {
        std::fprintf(stderr, "writeXml refused the document: %s\n", w.message().c_str());
        std::exit(1);
    }
    return out;
}

/// Path of the corpus file; generates it when missing.
inline std::string corpusPath(const CorpusSpec& spec) {
    std::string dir = cacheDir();
    std::filesystem::create_directories(dir);
    std::string path = dir + "/gen-" + vac::genPresetName(spec.preset) + "-" + std::to_string(spec.mb) + "mb.vac";
    if (std::filesystem::exists(path)) return path;
    std::fprintf(stderr, "generating %s ...\n", path.c_str());
    vac::GenOptions o;
    o.preset = spec.preset;
    o = vac::scaleGenOptions(o, std::uint64_t(spec.mb) * 1000000u,
                             [](const vac::Document& d) { return std::uint64_t(xmlText(d).size()); });
    std::string xml = xmlText(vac::generateDocument(o).document);
    if (vac::WriteResult w = vac::writeFileAtomic(path, xml); !w)
        std::fprintf(stderr, "cannot write %s: %s\n", path.c_str(), w.message().c_str());
    return path;
}

struct Corpus {
    CorpusSpec spec;
    std::string path;
    std::string bytes;
    vac::Document doc;
    std::uint64_t cells = 0;
    std::vector<double> numbers;  ///< every number of the XML text, in order
};

/// Every decimal number of an attribute value, converted with std::from_chars. Separators
/// are anything that cannot start a number (space, comma, brackets, sign suffixes, ...).
inline void convertNumbers(const char* p, const char* end, std::vector<double>& out) {
    while (p < end) {
        char c = *p;
        if ((c >= '0' && c <= '9') || c == '-' || c == '.') {
            double v;
            auto r = std::from_chars(p, end, v);
            if (r.ec == std::errc()) {
                out.push_back(v);
                p = r.ptr;
                continue;
            }
        }
        ++p;
    }
}

/// The pugixml flags of vac::readXml: what a conforming XML reader must do (character
/// references, attribute-value normalisation, line ends), so the reference parses the same.
constexpr unsigned kReaderParse = pugi::parse_default;

/// Reference reader: pugixml in place (the reader's flags), then every attribute's numbers.
inline std::size_t parseAndConvert(char* buffer, std::size_t size, pugi::xml_document& dom, std::vector<double>& out) {
    out.clear();
    if (!dom.load_buffer_inplace(buffer, size, kReaderParse, pugi::encoding_utf8)) return 0;
    std::size_t elements = 0;
    for (pugi::xml_node layer : dom.document_element().children()) {
        for (pugi::xml_node cell : layer.children()) {
            ++elements;
            for (pugi::xml_attribute a : cell.attributes()) {
                const char* v = a.value();
                convertNumbers(v, v + std::strlen(v), out);
            }
        }
    }
    return elements;
}

/// Reference writer: the same numbers, formatted with std::to_chars (shortest round trip)
/// into reused storage, one separator each. Returns the bytes written.
inline std::size_t writeNumbers(const std::vector<double>& numbers, std::vector<char>& buf) {
    if (buf.size() < numbers.size() * 26) buf.resize(numbers.size() * 26);
    char* p = buf.data();
    char* end = p + buf.size();
    for (double v : numbers) {
        p = std::to_chars(p, end, v).ptr;
        *p++ = ' ';
    }
    return static_cast<std::size_t>(p - buf.data());
}

/// Bytes the heap holds now (glibc: arena chunks in use plus mmapped chunks).
inline std::size_t heapInUse() {
    struct mallinfo2 m = mallinfo2();
    return m.uordblks + m.hblkhd;
}

/// Loaded once per process and kept: the bytes, the document, and the numbers.
inline const Corpus& corpus(const CorpusSpec& spec) {
    static std::map<std::string, std::unique_ptr<Corpus>> cache;
    auto& slot = cache[spec.name()];
    if (slot) return *slot;
    slot = std::make_unique<Corpus>();
    Corpus& c = *slot;
    c.spec = spec;
    c.path = corpusPath(spec);
    c.bytes = readFile(c.path);
    vac::Diagnostics diags;
    vac::ReadResult r = vac::readXml(std::string_view(c.bytes), vac::ReadOptions{}, diags);
    c.doc = std::move(r.document);
    c.cells = c.doc.cellCount();
    std::vector<char> copy(c.bytes.begin(), c.bytes.end());
    pugi::xml_document dom;
    parseAndConvert(copy.data(), copy.size(), dom, c.numbers);
    return c;
}

// ---------------------------------------------------------------------------------------
// Reporting: medians per benchmark name ("stage/preset/NMB"), then a table of ratios.

struct Sample {
    std::vector<double> seconds;  ///< time per iteration, one per repetition
    double bytes = 0, cells = 0;
    std::map<std::string, double> extra;  ///< other counters, last value
};

// Reads a child process's output from `fd` to its end (closing `fd`) and waits for the child;
// true when it exited with status 0.
inline bool childOutput(int fd, pid_t pid, std::string& text) {
    char buf[256];
    ssize_t n;
    while ((n = read(fd, buf, sizeof buf)) > 0) text.append(buf, static_cast<std::size_t>(n));
    close(fd);
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
}

inline double median(std::vector<double> v) {
    if (v.empty()) return 0;
    std::sort(v.begin(), v.end());
    std::size_t n = v.size();
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

class CollectingReporter : public benchmark::ConsoleReporter {
public:
    // CPU time by default: on a shared machine the wall clock also counts the time other
    // processes hold the CPU (page faults are CPU time of this process). Wall time with
    // VAC_BENCH_REAL_TIME, or for stages on several threads (CPU time adds them up).
    explicit CollectingReporter(bool realTime = std::getenv("VAC_BENCH_REAL_TIME") != nullptr) : realTime_(realTime) {}

    void ReportRuns(const std::vector<Run>& runs) override {
        for (const Run& r : runs) {
            if (r.run_type != Run::RT_Iteration || r.error_occurred || r.iterations == 0) continue;
            Sample& s = samples_[r.run_name.function_name];
            double t = realTime_ ? r.real_accumulated_time : r.cpu_accumulated_time;
            s.seconds.push_back(t / static_cast<double>(r.iterations));
            for (const auto& [k, c] : r.counters) {
                if (k == "bytes") s.bytes = c.value;
                else if (k == "cells") s.cells = c.value;
                else s.extra[k] = c.value;
            }
        }
        ConsoleReporter::ReportRuns(runs);
    }
    const std::map<std::string, Sample>& samples() const { return samples_; }

private:
    bool realTime_;
    std::map<std::string, Sample> samples_;
};

}  // namespace vacbench
