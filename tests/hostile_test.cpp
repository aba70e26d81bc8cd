// SPDX-License-Identifier: MIT
// Hostile inputs (spec 8.3): generated files built to exhaust memory or time are rejected
// with their LIMIT_* code, or read, validated and evaluated, within the stated bounds: peak
// memory at most kMemoryMultiple times the input size plus a constant, and time linear in
// the input (asserted as a generous bound on CPU time).
#include <algorithm>
#include <ctime>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "test_util.hpp"
#include "vac/io.hpp"
#include "vac/validate.hpp"
#include "vac/xml.hpp"
#if __has_include("vac/slice.hpp")
#include "vac/slice.hpp"
#define VAC_HOSTILE_SLICE 1
#endif

using namespace vac;

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif
#ifdef NDEBUG
constexpr bool kOptimized = true;
#else
constexpr bool kOptimized = false;
#endif

// The bound of spec 8.3: peak memory while reading N bytes is below 64 N + 64 MiB, or
// 256 N + 64 MiB for the binary encoding (a cell can take two bytes there).
constexpr double kMemoryMultiple = 64.0;
constexpr double kBinaryMemoryMultiple = 256.0;
constexpr double kMemoryConstant = 64.0 * 1024 * 1024;
// Debug and sanitizer builds are several times slower: they run a quarter of each input,
// and their time bound is scaled.
constexpr std::size_t big(std::size_t n) { return kOptimized && !kSanitized ? n : n / 4; }
constexpr double kTimeScale = (kOptimized ? 1.0 : 4.0) * (kSanitized ? 4.0 : 1.0);

// Peak resident memory since the last reset, from /proc (Linux): clear_refs "5" resets the
// high-water mark, so each measurement sees only its own peak.
long statusKb(const char* field) {
    std::ifstream in("/proc/self/status");
    std::string line;
    std::size_t n = std::strlen(field);
    while (std::getline(in, line))
        if (line.compare(0, n, field) == 0) return std::stol(line.substr(n + 1));
    return -1;
}
bool resetPeak() {
    std::ofstream out("/proc/self/clear_refs");
    out << "5";
    out.flush();
    return static_cast<bool>(out);
}

struct Cost {
    double seconds = 0.0;
    double peakBytes = -1.0;  // < 0: unknown on this system
};

Cost measure(const std::function<void()>& work) {
#if defined(__GLIBC__)
    // Give freed memory back first, so that what the work allocates shows in the RSS.
    malloc_trim(0);
#endif
    bool reset = resetPeak();
    long before = statusKb("VmRSS:");
    // CPU time, not wall-clock: the bound must not depend on what else the machine runs.
    std::clock_t t0 = std::clock();
    work();
    Cost c;
    c.seconds = static_cast<double>(std::clock() - t0) / CLOCKS_PER_SEC;
    long peak = statusKb("VmHWM:");
    if (reset && before >= 0 && peak >= 0) c.peakBytes = static_cast<double>(peak - before) * 1024.0;
    return c;
}

// Asserts the bounds of 8.3 for an input of `inputBytes` and a bound on CPU seconds
// (for an optimized, unsanitized build), and prints what was measured.
void expectWithin(const Cost& c, std::size_t inputBytes, double seconds, const char* what,
                  double multiple = kMemoryMultiple) {
    std::printf("[hostile] %-40s %10zu bytes  %8.3f s  peak %8.1f MiB (%.1f x input)\n", what, inputBytes, c.seconds,
                c.peakBytes / (1024.0 * 1024.0), c.peakBytes / static_cast<double>(inputBytes));
    EXPECT_LT(c.seconds, seconds * kTimeScale) << what;
    // Sanitizers keep freed memory in quarantine and shadow every byte: memory is only
    // checked in plain builds.
    if (!kSanitized && c.peakBytes >= 0)
        EXPECT_LT(c.peakBytes, multiple * static_cast<double>(inputBytes) + kMemoryConstant) << what;
}

std::string doc(const std::string& layerContent) {
    return "<vac version=\"1.0\"><layer>" + layerContent + "</layer></vac>";
}

std::string repeat(const std::string& s, std::size_t n) {
    std::string out;
    out.reserve(s.size() * n);
    for (std::size_t i = 0; i < n; ++i) out += s;
    return out;
}

struct Outcome {
    ReadResult result;
    Diagnostics diags;
    Cost cost;
};

// Reads (and, when it reads, validates and slices at one time inside the range) under `opt`.
Outcome readHostile(const std::string& text, const ReadOptions& opt, bool evaluate = true) {
    Outcome o;
    o.cost = measure([&] {
        o.result = readDocument(std::vector<char>(text.begin(), text.end()), opt, o.diags);
        if (!o.result.ok()) return;
        validate(o.result.document, ValidateOptions{}, o.diags, &o.result.sourceMap);
#ifdef VAC_HOSTILE_SLICE
        if (evaluate) {
            SliceResult s = slice(o.result.document, 0.5);
            (void)s;
        }
#else
        (void)evaluate;
#endif
    });
    return o;
}

}  // namespace

TEST(Hostile, DeepNestingOfKeptElements) {
    // 300 000 nested extension elements inside a cell: LIMIT_DEPTH, found without recursion.
    const std::size_t depth = big(300000);
    std::string text = doc("<key-vertex id=\"1\" time=\"0\" position=\"0 0\">" + repeat("<x:a>", depth) +
                           repeat("</x:a>", depth) + "</key-vertex>");
    Outcome o = readHostile(text, ReadOptions{});
    EXPECT_TRUE(test::hasCode(o.diags, Code::LimitDepth)) << test::dump(o.diags);
    EXPECT_EQ(o.result.status, ReadStatus::LimitExceeded);
    expectWithin(o.cost, text.size(), 2.0, "deep nesting (300k)");
}

TEST(Hostile, DeepNestingOfUnknownElementsUnderTheRoot) {
    const std::size_t depth = big(300000);
    std::string text = "<vac version=\"1.0\">" + repeat("<a>", depth) + repeat("</a>", depth) + "</vac>";
    Outcome o = readHostile(text, ReadOptions{});
    EXPECT_TRUE(test::hasCode(o.diags, Code::LimitDepth)) << test::dump(o.diags);
    expectWithin(o.cost, text.size(), 2.0, "deep nesting under <vac> (300k)");
}

TEST(Hostile, CurveOfFiftyMegabytesOfCommas) {
    // Every sample has two commas: 25 M "samples" is above the default of 10 M, rejected
    // before anything is allocated for them.
    std::string text = doc("<key-closed-edge id=\"1\" time=\"0\" curve=\"" + std::string(50u << 20, ',') + "\"/>");
    Outcome o = readHostile(text, ReadOptions{});
    EXPECT_TRUE(test::hasCode(o.diags, Code::LimitSamples)) << test::dump(o.diags);
    EXPECT_EQ(o.result.status, ReadStatus::LimitExceeded);
    expectWithin(o.cost, text.size(), 3.0, "curve of 50 MB of commas");
}

TEST(Hostile, IdListOfMillionsBeyondASmallLimit) {
    ReadOptions opt;
    opt.limits.maxListLength = 1000;
    std::string ids;
    for (std::size_t i = 0; i < big(3000000); ++i) ids += std::to_string(i % 1000) + ' ';
    std::string text = doc("<inbetween-face id=\"1\" before=\"" + ids + "\"/>");
    Outcome o = readHostile(text, opt);
    EXPECT_TRUE(test::hasCode(o.diags, Code::LimitCycleLength)) << test::dump(o.diags);
    EXPECT_EQ(o.result.status, ReadStatus::LimitExceeded);
    expectWithin(o.cost, text.size(), 2.0, "3 M ids, limit 1000");
}

TEST(Hostile, MillionCellsBeyondASmallLimit) {
    ReadOptions opt;
    opt.limits.maxCells = 1000;
    std::string text = doc(repeat("<key-vertex id=\"1\" time=\"0\" position=\"0 0\"/>", big(1000000)));
    Outcome o = readHostile(text, opt);
    EXPECT_TRUE(test::hasCode(o.diags, Code::LimitCells)) << test::dump(o.diags);
    expectWithin(o.cost, text.size(), 3.0, "1 M cells, limit 1000");
}

TEST(Hostile, ManyLayersBeyondTheLimit) {
    ReadOptions opt;
    opt.limits.maxLayers = 100;
    std::string text = "<vac version=\"1.0\">" + repeat("<layer/>", big(1000000)) + "</vac>";
    Outcome o = readHostile(text, opt);
    EXPECT_TRUE(test::hasCode(o.diags, Code::LimitLayers)) << test::dump(o.diags);
    expectWithin(o.cost, text.size(), 2.0, "1 M layers, limit 100");
}

TEST(Hostile, LongStringBeyondASmallLimit) {
    ReadOptions opt;
    opt.limits.maxStringBytes = 1000;
    std::string text = "<vac version=\"1.0\"><layer name=\"" + std::string(20u << 20, 'n') + "\"/></vac>";
    Outcome o = readHostile(text, opt);
    EXPECT_TRUE(test::hasCode(o.diags, Code::LimitString)) << test::dump(o.diags);
    expectWithin(o.cost, text.size(), 2.0, "20 MB string, limit 1000");
}

TEST(Hostile, LongIdTimesManyBadAttributes) {
    // A 1 MB id (leading zeros are digits) on a cell with 100 000 unknown attributes: every
    // diagnostic must not copy the id, or the work is quadratic.
    std::string attrs;
    for (std::size_t i = 0; i < big(100000); ++i) attrs += " u" + std::to_string(i) + "=\"\"";
    std::string text =
        doc("<key-vertex id=\"" + std::string(1u << 20, '0') + "1\" time=\"0\" position=\"0 0\"" + attrs + "/>");
    Outcome o = readHostile(text, ReadOptions{});
    EXPECT_TRUE(test::hasCode(o.diags, Code::UnknownAttribute)) << test::dump(o.diags);
    expectWithin(o.cost, text.size(), 2.0, "1 MB id x 100k bad attributes");
}

TEST(Hostile, ManyDistinctErrors) {
    // 500 000 cells, each with two errors: the diagnostics stay linear in the input.
    std::string cells;
    for (std::size_t i = 0; i < big(500000); ++i) cells += "<key-vertex id=\"" + std::to_string(i) + "\" time=\"x\"/>";
    std::string text = doc(cells);
    Outcome o = readHostile(text, ReadOptions{});
    EXPECT_TRUE(test::hasCode(o.diags, Code::BadNumber)) << test::dump(o.diags);
    EXPECT_TRUE(test::hasCode(o.diags, Code::MissingAttribute));
    expectWithin(o.cost, text.size(), 8.0, "500k cells with 2 errors each");
}

TEST(Hostile, ManyDistinctUnknownElements) {
    // The densest diagnostics: one per 8-byte element, each a distinct issue (names differ).
    std::string cells;
    for (std::size_t i = 0; i < big(500000); ++i) cells += "<u" + std::to_string(i) + "/>";
    std::string text = doc(cells);
    Outcome o = readHostile(text, ReadOptions{});
    EXPECT_TRUE(test::hasCode(o.diags, Code::UnknownElement)) << test::dump(o.diags);
    expectWithin(o.cost, text.size(), 8.0, "500k distinct unknown elements");
}

TEST(Hostile, AnimatedCycleWhoseLinksLoopForever) {
    // Two key faces' worth of nodes whose next links and temporal links loop without ever
    // reaching the starting node: validation and evaluation must terminate.
    std::string nodes;
    const int k = static_cast<int>(big(20000));
    for (int i = 1; i <= k; ++i) {
        int next = i == k ? 2 : i + 1;  // 1 -> 2 -> ... -> k -> 2: never back to n0
        int prev = i == 1 ? k : i - 1;
        nodes += std::to_string(i) + ":(" + std::to_string(10 + i % 3) + "+," + std::to_string(prev) + "," +
                 std::to_string(next) + "," + std::to_string(next) + "," + std::to_string(prev) + ") ";
    }
    std::string text =
        doc("<key-vertex id=\"1\" time=\"0\" position=\"0 0\"/>"
            "<key-vertex id=\"2\" time=\"1\" position=\"0 0\"/>"
            "<key-closed-edge id=\"10\" time=\"0\" curve=\"0,0,1 10,0,1 0,0,1\"/>"
            "<key-closed-edge id=\"11\" time=\"1\" curve=\"0,0,1 10,0,1 0,0,1\"/>"
            "<inbetween-closed-edge id=\"12\" before=\"[10+]\" after=\"[11+]\"/>"
            "<key-face id=\"20\" time=\"0\" cycles=\"[10+]\"/>"
            "<key-face id=\"21\" time=\"1\" cycles=\"[11+]\"/>"
            "<inbetween-face id=\"30\" before=\"20\" after=\"21\" cycles=\"[" +
            nodes + "]\"/>");
    Outcome o = readHostile(text, ReadOptions{});
    ASSERT_TRUE(o.result.ok()) << test::dump(o.diags);
    // The orbit rules (spec 3.8) belong to the full validator; before it is built only the
    // termination and the bounds are checked.
    if (findCode("CYCLE_ORBIT")) EXPECT_TRUE(o.diags.hasErrors()) << "a looping animated cycle must not validate";
    expectWithin(o.cost, text.size(), 5.0, "animated cycle looping (20k nodes)");
}

TEST(Hostile, ThousandsOfCyclesOverThousandsOfEdges) {
    // A ring of 1000 open edges, and a face with 1000 cycles, each running the whole ring
    // (1 M halfedges): validation must stay near-linear in the halfedges.
    const int n = 1000;
    std::string cells;
    for (int i = 0; i < n; ++i) {
        double a = 6.283185307179586 * i / n;
        cells += "<key-vertex id=\"" + std::to_string(i) + "\" time=\"0\" position=\"" +
                 std::to_string(100 * std::cos(a)) + " " + std::to_string(100 * std::sin(a)) + "\"/>";
    }
    for (int i = 0; i < n; ++i) {
        int j = (i + 1) % n;
        double a = 6.283185307179586 * i / n, b = 6.283185307179586 * j / n;
        cells += "<key-open-edge id=\"" + std::to_string(n + i) + "\" time=\"0\" start=\"" + std::to_string(i) +
                 "\" end=\"" + std::to_string(j) + "\" curve=\"" + std::to_string(100 * std::cos(a)) + "," +
                 std::to_string(100 * std::sin(a)) + ",1 " + std::to_string(100 * std::cos(b)) + "," +
                 std::to_string(100 * std::sin(b)) + ",1\"/>";
    }
    std::string ring;
    for (int i = 0; i < n; ++i) ring += std::to_string(n + i) + "+ ";
    std::string cycles;
    for (int c = 0; c < n; ++c) cycles += "[" + ring + "] ";
    cells += "<key-face id=\"" + std::to_string(3 * n) + "\" time=\"0\" cycles=\"" + cycles + "\"/>";
    std::string text = doc(cells);
    Outcome o = readHostile(text, ReadOptions{});
    ASSERT_TRUE(o.result.ok()) << test::dump(o.diags);
    expectWithin(o.cost, text.size(), 10.0, "1000 cycles x 1000 edges");
}

TEST(Hostile, ManyAnimatedCyclesOverManyNodes) {
    // An inbetween face with 300 animated cycles of 3000 nodes each over one inbetween edge:
    // the animated-cycle checks must not be quadratic in the nodes.
    const int cyclesCount = static_cast<int>(big(300)), nodeCount = 3000;
    std::string nodes;
    for (int i = 1; i <= nodeCount; ++i) {
        int next = i == nodeCount ? 1 : i + 1;
        int prev = i == 1 ? nodeCount : i - 1;
        nodes += std::to_string(i) + ":(12+," + std::to_string(prev) + "," + std::to_string(next) + ",_,_) ";
    }
    std::string cycles;
    for (int c = 0; c < cyclesCount; ++c) cycles += "[" + nodes + "] ";
    std::string text =
        doc("<key-closed-edge id=\"10\" time=\"0\" curve=\"0,0,1 10,0,1 10,10,1 0,0,1\"/>"
            "<key-closed-edge id=\"11\" time=\"1\" curve=\"0,0,1 10,0,1 10,10,1 0,0,1\"/>"
            "<inbetween-closed-edge id=\"12\" before=\"[10+]\" after=\"[11+]\"/>"
            "<inbetween-face id=\"30\" cycles=\"" +
            cycles + "\"/>");
    Outcome o = readHostile(text, ReadOptions{});
    ASSERT_TRUE(o.result.ok()) << test::dump(o.diags);
    expectWithin(o.cost, text.size(), 10.0, "300 animated cycles x 3000 nodes");
}

TEST(Hostile, ZlibBomb) {
    // A binary file whose compressed payload inflates far beyond the input: rejected by the
    // compression-ratio limit (or the byte limit) before the payload is inflated.
    Document d;
    d.layers.emplace_back();
    KeyEdge e;
    e.id = 1;
    e.closed = true;
    e.curve.assign(big(2000000), Sample{0.0, 0.0, 0.0});
    d.layers[0].keyEdges.push_back(e);
    d.layers[0].order.push_back(CellRef{CellKind::KeyEdge, 0});
    WriteOptions wo;
    wo.format = Format::Binary;
    wo.compress = true;
    wo.level = 9;
    std::string bytes;
    if (WriteResult w = encodeDocument(d, wo, bytes); !w)
        GTEST_SKIP() << "no binary encoding in this build: " << w.message();
    d = Document();
    ASSERT_LT(bytes.size(), 1u << 20) << "the payload should compress well";
    for (int which = 0; which < 2; ++which) {
        ReadOptions opt;
        if (which == 0) opt.limits.maxCompressionRatio = 10;
        else opt.limits.maxBytes = 1u << 16;  // below the payload: zero samples take a quarter byte each (spec 10.4.2)
        Outcome o = readHostile(bytes, opt, false);
        EXPECT_FALSE(o.result.ok()) << test::dump(o.diags);
        bool limit = false;
        for (const Diagnostic& x : o.diags.items())
            limit |= x.severity == Severity::Fatal && std::strncmp(codeInfo(x.code).name, "LIMIT_", 6) == 0;
        EXPECT_TRUE(limit) << test::dump(o.diags);
        // Rejected before inflating: well under the size the payload would take.
        expectWithin(o.cost, bytes.size(), 1.0,
                     which == 0 ? "zlib bomb, ratio limit 10" : "zlib bomb, byte limit 64 KB");
        if (!kSanitized && o.cost.peakBytes >= 0) EXPECT_LT(o.cost.peakBytes, 32.0 * 1024 * 1024);
    }
}

namespace {

// A binary container (spec 10.2) around `payload`, uncompressed: what a hostile writer would
// produce by hand. CRC-32 (IEEE, reflected) computed here so the test needs no zlib.
std::uint32_t crc32(const std::string& s) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (unsigned char b : s) {
        c ^= b;
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return ~c;
}
void putLe(std::string& out, std::uint64_t v, int bytes) {
    for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xFF));
}
std::string container(const std::string& payload) {
    std::string out("\x89VAC\r\n\x1a\n", 8);
    putLe(out, 1, 2);  // version 1.0
    putLe(out, 0, 2);
    putLe(out, 0, 4);  // flags
    putLe(out, 0, 4);  // no compression
    putLe(out, crc32(payload), 4);
    putLe(out, payload.size(), 8);
    putLe(out, payload.size(), 8);
    return out + payload;
}
void putVarint(std::string& out, std::uint64_t v) {
    while (v >= 0x80) {
        out.push_back(static_cast<char>((v & 0x7F) | 0x80));
        v >>= 7;
    }
    out.push_back(static_cast<char>(v));
}
// Field `field` (length-delimited) holding `body`.
std::string lengthDelimited(int field, const std::string& body) {
    std::string out;
    putVarint(out, static_cast<std::uint64_t>(field) << 3 | 2);
    putVarint(out, body.size());
    return out + body;
}

bool binaryBuilt() {
    std::string bytes;
    WriteOptions wo;
    wo.format = Format::Binary;
    return encodeDocument(Document(), wo, bytes).ok();
}

}  // namespace

TEST(Hostile, BinaryMillionEmptyLayers) {
    // Document.layers (field 4) repeated a million times, empty: two bytes per layer.
    if (!binaryBuilt()) GTEST_SKIP() << "no binary encoding in this build";
    std::string payload = repeat(lengthDelimited(4, ""), big(1000000));
    std::string bytes = container(payload);
    Outcome o = readHostile(bytes, ReadOptions{});
    EXPECT_TRUE(test::hasCode(o.diags, Code::LimitLayers)) << test::dump(o.diags);
    expectWithin(o.cost, bytes.size(), 3.0, "binary: 1 M empty layers");
}

TEST(Hostile, BinaryMillionEmptyCells) {
    // One layer whose key_vertices (field 4) are a million empty messages: each cell costs
    // two input bytes, the densest a file can be.
    if (!binaryBuilt()) GTEST_SKIP() << "no binary encoding in this build";
    std::string layer = repeat(lengthDelimited(4, ""), big(1000000));
    std::string bytes = container(lengthDelimited(4, layer));
    Outcome o = readHostile(bytes, ReadOptions{});
    EXPECT_TRUE(o.result.ok()) << test::dump(o.diags);
    expectWithin(o.cost, bytes.size(), 5.0, "binary: 1 M empty cells", kBinaryMemoryMultiple);
    // Beyond a small limit: rejected before the Protobuf parse allocates the cells.
    ReadOptions opt;
    opt.limits.maxCells = 1000;
    Outcome small = readHostile(bytes, opt);
    EXPECT_TRUE(test::hasCode(small.diags, Code::LimitCells)) << test::dump(small.diags);
    expectWithin(small.cost, bytes.size(), 1.0, "binary: 1 M empty cells, limit 1000", 8.0);
}
