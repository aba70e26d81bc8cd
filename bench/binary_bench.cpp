// SPDX-License-Identifier: MIT
// The binary encoding against the XML encoding (spec 10), on a large synthetic document of
// VPaint-like animated strokes (short decimals: x, y with 3 decimals, widths with 2), with a
// bare pugixml parse and a bare Protobuf parse of the same content as the reference limits.
//
//   binary_bench [--strokes=N] [--file=FILE.vac|.vacb] [Google Benchmark flags]
//   binary_bench --profile-read=N   (only N binary reads, to profile the reader)
//   binary_bench --profile-write=N [--level=L] [--threads=T]  (only N binary writes, zlib level L
//                                  and WriteOptions::threads T if given)
//
// MB/s count the encoded bytes of each stage's input (readers) or output (writers); cells/s
// count the document's cells. Run with GLIBC_TUNABLES=glibc.malloc.hugetlb=1 too: on this
// VM fresh 4 KiB pages cost ~10 us each (../shared/reference/perf-limits.md).
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>
#include <string>

#include <benchmark/benchmark.h>
#include <google/protobuf/arena.h>
#include <pugixml.hpp>
#include <zlib.h>

#include "binary_oracle.hpp"
#include "vac.pb.h"
#include "vac/binary.hpp"
#include "vac/builder.hpp"
#include "vac/io.hpp"
#include "vac/xml.hpp"

namespace {

using namespace vac;

// A smooth random walk with 3-decimal coordinates: each value is the double nearest to a
// short decimal, as when read from text.
std::vector<Sample> stroke(std::mt19937_64& rng, double x0, double y0, int n) {
    std::vector<Sample> s;
    s.reserve(static_cast<std::size_t>(n));
    long x = static_cast<long>(x0 * 1000), y = static_cast<long>(y0 * 1000);
    long dx = 0, dy = 0;
    long w = 150 + static_cast<long>(rng() % 300);  // width in hundredths
    for (int i = 0; i < n; ++i) {
        dx += static_cast<long>(rng() % 2001) - 1000;
        dy += static_cast<long>(rng() % 2001) - 1000;
        x += dx;
        y += dy;
        if (rng() % 4 == 0) w += static_cast<long>(rng() % 21) - 10;
        s.push_back({static_cast<double>(x) / 1000.0, static_cast<double>(y) / 1000.0, static_cast<double>(w) / 100.0});
    }
    return s;
}

// Animated strokes: each is a key open edge at t and at t+1 between key vertices, plus the
// inbetween vertices and the inbetween open edge that animate it (9 cells, 2 curves).
Document makeDocument(int strokes) {
    std::mt19937_64 rng(20151109);
    Document doc;
    doc.playback = Playback{0, 48, 24, PlayMode::Loop, false, {}};
    doc.canvas = Canvas{0, 0, 1920, 1080, {}};
    doc.layers.emplace_back();
    LayerBuilder b(doc, 0);
    for (int i = 0; i < strokes; ++i) {
        double t = static_cast<double>(i % 48);
        int n = 20 + static_cast<int>(std::exponential_distribution<double>(1.0 / 18.0)(rng));
        double x0 = static_cast<double>(rng() % 1920000) / 1000.0, y0 = static_cast<double>(rng() % 1080000) / 1000.0;
        std::vector<Sample> c0 = stroke(rng, x0, y0, n), c1 = stroke(rng, x0 + 1.5, y0 - 0.5, n);
        Color color{static_cast<double>(rng() % 256), static_cast<double>(rng() % 256),
                    static_cast<double>(rng() % 256), 1};
        Id a0 = b.keyVertex(t, {c0.front().x, c0.front().y});
        Id b0 = b.keyVertex(t, {c0.back().x, c0.back().y});
        Id e0 = b.keyOpenEdge(t, a0, b0, c0, color);
        Id a1 = b.keyVertex(t + 1, {c1.front().x, c1.front().y});
        Id b1 = b.keyVertex(t + 1, {c1.back().x, c1.back().y});
        Id e1 = b.keyOpenEdge(t + 1, a1, b1, c1, color);
        Id ia = b.inbetweenVertex(a0, a1);
        Id ib = b.inbetweenVertex(b0, b1);
        b.inbetweenOpenEdge(halfedgePath({forward(e0)}), halfedgePath({forward(e1)}), {{ia}}, {{ib}}, color);
    }
    return doc;
}

struct Data {
    Document doc;
    std::string xml, binary, zlib1, zlib6, payload;
    double cells = 0;
    std::string name;
};

Data* gData = nullptr;

// threads: WriteOptions::threads (0: one per core for a large layer).
std::string encodeBinary(const Document& doc, bool compress, int level, unsigned threads = 0) {
    std::string out;
    WriteOptions options{Format::Binary, compress, level};
    options.threads = threads;
    if (WriteResult w = writeBinary(doc, options, out); !w) {
        std::fprintf(stderr, "writeBinary: %s\n", w.message().c_str());
        std::exit(1);
    }
    return out;
}

void setup(Document doc, std::string name) {
    gData = new Data;
    Data& d = *gData;
    d.doc = std::move(doc);
    d.name = std::move(name);
    d.cells = static_cast<double>(d.doc.cellCount());
    if (WriteResult w = writeXml(d.doc, d.xml); !w) {
        std::fprintf(stderr, "writeXml refused %s: %s\n", d.name.c_str(), w.message().c_str());
        std::exit(1);
    }
    d.binary = encodeBinary(d.doc, false, -1);
    d.zlib1 = encodeBinary(d.doc, true, 1);
    d.zlib6 = encodeBinary(d.doc, true, 6);
    d.payload = d.binary.substr(kBinaryHeaderSize);
    // Self-check: both encodings give back the document.
    for (const std::string* s : {&d.xml, &d.binary, &d.zlib6}) {
        Diagnostics diags;
        ReadResult r = readDocument(std::vector<char>(s->begin(), s->end()), ReadOptions{}, diags);
        if (!r.ok() || !(r.document == d.doc)) {
            std::fprintf(stderr, "self-check failed\n");
            std::exit(1);
        }
    }
    // Self-check: the zlib 1 file holds exactly one compress2 stream of the payload.
    {
        std::string z(compressBound(static_cast<uLong>(d.payload.size())), '\0');
        uLongf n = static_cast<uLongf>(z.size());
        compress2(reinterpret_cast<Bytef*>(&z[0]), &n, reinterpret_cast<const Bytef*>(d.payload.data()),
                  static_cast<uLong>(d.payload.size()), 1);
        z.resize(n);
        if (d.zlib1.compare(kBinaryHeaderSize, std::string::npos, z) != 0) {
            std::fprintf(stderr, "self-check failed: zlib 1 stream\n");
            std::exit(1);
        }
    }
    std::string xmlZ;
    {
        uLongf n = compressBound(static_cast<uLong>(d.xml.size()));
        xmlZ.resize(n);
        compress2(reinterpret_cast<Bytef*>(&xmlZ[0]), &n, reinterpret_cast<const Bytef*>(d.xml.data()),
                  static_cast<uLong>(d.xml.size()), 6);
        xmlZ.resize(n);
    }
    const double x = static_cast<double>(d.xml.size());
    std::printf("document %s: %.0f cells\n", d.name.c_str(), d.cells);
    std::printf("  XML            %12zu bytes  1.000\n", d.xml.size());
    std::printf("  XML + zlib -6  %12zu bytes  %.3f\n", xmlZ.size(), static_cast<double>(xmlZ.size()) / x);
    std::printf("  binary         %12zu bytes  %.3f\n", d.binary.size(), static_cast<double>(d.binary.size()) / x);
    std::printf("  binary zlib -1 %12zu bytes  %.3f\n", d.zlib1.size(), static_cast<double>(d.zlib1.size()) / x);
    std::printf("  binary zlib -6 %12zu bytes  %.3f\n", d.zlib6.size(), static_cast<double>(d.zlib6.size()) / x);
    std::string z9 = encodeBinary(d.doc, true, 9);
    std::printf("  binary zlib -9 %12zu bytes  %.3f\n", z9.size(), static_cast<double>(z9.size()) / x);
    std::fflush(stdout);
}

void rates(benchmark::State& state, std::size_t bytes) {
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
    state.SetItemsProcessed(static_cast<std::int64_t>(static_cast<double>(state.iterations()) * gData->cells));
    state.counters["cells/s"] =
        benchmark::Counter(gData->cells * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// Reads from a fresh copy of the file's bytes (as read from disk); the copy and the freeing
// of the previous document are not timed, except for small files, where pausing the timer
// would cost more than the copy (a few microseconds against well under one).
void readEncoded(benchmark::State& state, const std::string& bytes) {
    std::unique_ptr<ReadResult> previous;
    const bool pause = bytes.size() > (1u << 20);
    for (auto _ : state) {
        if (pause) state.PauseTiming();
        previous.reset();
        std::vector<char> copy(bytes.begin(), bytes.end());
        if (pause) state.ResumeTiming();
        Diagnostics diags;
        auto r = std::make_unique<ReadResult>(readDocument(std::move(copy), ReadOptions{}, diags));
        benchmark::DoNotOptimize(r->document.layers.data());
        if (!r->ok()) state.SkipWithError("read failed");
        previous = std::move(r);
    }
    rates(state, bytes.size());
}

void BM_XmlRead(benchmark::State& state) { readEncoded(state, gData->xml); }
void BM_BinaryRead(benchmark::State& state) { readEncoded(state, gData->binary); }
void BM_BinaryReadZlib1(benchmark::State& state) { readEncoded(state, gData->zlib1); }
void BM_BinaryReadZlib6(benchmark::State& state) { readEncoded(state, gData->zlib6); }

void BM_XmlWrite(benchmark::State& state) {
    std::size_t n = 0;
    for (auto _ : state) {
        std::string s;
        if (!writeXml(gData->doc, s).ok()) state.SkipWithError("writeXml refused the document");
        n = s.size();
        benchmark::DoNotOptimize(s.data());
    }
    rates(state, n);
}

void writeBinaryBench(benchmark::State& state, bool compress, int level, unsigned threads = 0) {
    std::size_t n = 0;
    for (auto _ : state) {
        std::string s = encodeBinary(gData->doc, compress, level, threads);
        n = s.size();
        benchmark::DoNotOptimize(s.data());
    }
    rates(state, n);
}
void BM_BinaryWrite(benchmark::State& state) { writeBinaryBench(state, false, -1); }
void BM_BinaryWrite1Thread(benchmark::State& state) { writeBinaryBench(state, false, -1, 1); }
void BM_BinaryWriteZlib1(benchmark::State& state) { writeBinaryBench(state, true, 1); }
void BM_BinaryWriteZlib1OneThread(benchmark::State& state) { writeBinaryBench(state, true, 1, 1); }
void BM_BinaryWriteZlib6(benchmark::State& state) { writeBinaryBench(state, true, 6); }

// The writer as it was before the direct encoder: the document as a libprotobuf message tree
// (the tests' oracle), serialised, with the container's CRC-32 and header.
void BM_WriteViaMessages(benchmark::State& state) {
    std::size_t n = 0;
    for (auto _ : state) {
        google::protobuf::Arena arena;
        auto* m = google::protobuf::Arena::CreateMessage<pb::Document>(&arena);
        std::string error;
        if (!binary::toMessage(gData->doc, *m, error)) state.SkipWithError("toMessage failed");
        const std::size_t size = m->ByteSizeLong();
        std::string out(kBinaryHeaderSize + size, '\0');
        m->SerializeWithCachedSizesToArray(reinterpret_cast<std::uint8_t*>(&out[kBinaryHeaderSize]));
        uLong c = crc32(0, reinterpret_cast<const Bytef*>(out.data() + kBinaryHeaderSize), static_cast<uInt>(size));
        benchmark::DoNotOptimize(c);
        n = out.size();
        benchmark::DoNotOptimize(out.data());
    }
    rates(state, n);
}

// Reference limits: what the parsers themselves cost on the same content.
void BM_BarePugixmlParse(benchmark::State& state) {
    const bool pause = gData->xml.size() > (1u << 20);  // as in readEncoded
    for (auto _ : state) {
        if (pause) state.PauseTiming();
        std::vector<char> copy(gData->xml.begin(), gData->xml.end());
        if (pause) state.ResumeTiming();
        pugi::xml_document dom;
        pugi::xml_parse_result r =
            dom.load_buffer_inplace(copy.data(), copy.size(), pugi::parse_default, pugi::encoding_utf8);
        if (!r) state.SkipWithError("parse failed");
        benchmark::DoNotOptimize(dom.first_child());
    }
    rates(state, gData->xml.size());
}

void BM_BareProtobufParse(benchmark::State& state) {
    google::protobuf::ArenaOptions o;
    o.start_block_size = 64 << 10;
    o.max_block_size = 16 << 20;
    for (auto _ : state) {
        google::protobuf::Arena arena(o);
        auto* m = google::protobuf::Arena::CreateMessage<pb::Document>(&arena);
        if (!m->ParseFromArray(gData->payload.data(), static_cast<int>(gData->payload.size())))
            state.SkipWithError("parse failed");
        benchmark::DoNotOptimize(m);
    }
    rates(state, gData->binary.size());
}

// What deflate itself costs: a bare compress2 of the payload at level 1 (the writer's default).
void BM_Compress2(benchmark::State& state) {
    std::string z(compressBound(static_cast<uLong>(gData->payload.size())), '\0');
    uLongf n = 0;
    for (auto _ : state) {
        n = static_cast<uLongf>(z.size());
        if (compress2(reinterpret_cast<Bytef*>(&z[0]), &n, reinterpret_cast<const Bytef*>(gData->payload.data()),
                      static_cast<uLong>(gData->payload.size()), 1) != Z_OK)
            state.SkipWithError("compress2 failed");
        benchmark::DoNotOptimize(z.data());
    }
    rates(state, static_cast<std::size_t>(n));
}

void BM_Crc32(benchmark::State& state) {
    for (auto _ : state) {
        uLong c =
            crc32(0, reinterpret_cast<const Bytef*>(gData->payload.data()), static_cast<uInt>(gData->payload.size()));
        benchmark::DoNotOptimize(c);
    }
    rates(state, gData->payload.size());
}

}  // namespace

int main(int argc, char** argv) {
    int strokes = 60000;
    int profileReads = 0, profileWrites = 0, level = 0;
    unsigned threads = 0;
    std::string file;
    std::vector<char*> rest;
    for (int i = 0; i < argc; ++i) {
        if (std::strncmp(argv[i], "--strokes=", 10) == 0) strokes = std::atoi(argv[i] + 10);
        else if (std::strncmp(argv[i], "--file=", 7) == 0) file = argv[i] + 7;
        else if (std::strncmp(argv[i], "--profile-read=", 15) == 0) profileReads = std::atoi(argv[i] + 15);
        else if (std::strncmp(argv[i], "--profile-write=", 16) == 0) profileWrites = std::atoi(argv[i] + 16);
        else if (std::strncmp(argv[i], "--level=", 8) == 0) level = std::atoi(argv[i] + 8);
        else if (std::strncmp(argv[i], "--threads=", 10) == 0) threads = static_cast<unsigned>(std::atoi(argv[i] + 10));
        else rest.push_back(argv[i]);
    }
    if (profileReads > 0) {
        // Only the binary reader, for `perf record`: no other stage runs.
        const std::string bytes = encodeBinary(makeDocument(strokes), false, -1);
        for (int i = 0; i < profileReads; ++i) {
            Diagnostics diags;
            ReadResult r = readBinary(bytes, ReadOptions{}, diags);
            if (!r.ok()) return 1;
        }
        return 0;
    }
    if (profileWrites > 0) {
        // Only the binary writer (level 0: uncompressed).
        const Document doc = makeDocument(strokes);
        std::size_t bytes = 0;
        for (int i = 0; i < profileWrites; ++i) bytes += encodeBinary(doc, level > 0, level, threads).size();
        std::printf("%zu bytes written\n", bytes);
        return 0;
    }
    if (!file.empty()) {
        Diagnostics diags;
        ReadResult r = readDocumentFile(file, ReadOptions{}, diags);
        if (!r.ok()) {
            std::fprintf(stderr, "cannot read %s\n", file.c_str());
            return 1;
        }
        setup(std::move(r.document), file);
    } else {
        setup(makeDocument(strokes), std::to_string(strokes) + " animated strokes");
    }
    int n = static_cast<int>(rest.size());
    benchmark::Initialize(&n, rest.data());
    for (auto* b :
         {benchmark::RegisterBenchmark("xml/read", BM_XmlRead), benchmark::RegisterBenchmark("xml/write", BM_XmlWrite),
          benchmark::RegisterBenchmark("binary/read", BM_BinaryRead),
          benchmark::RegisterBenchmark("binary/read_zlib1", BM_BinaryReadZlib1),
          benchmark::RegisterBenchmark("binary/read_zlib6", BM_BinaryReadZlib6),
          benchmark::RegisterBenchmark("binary/write", BM_BinaryWrite),
          benchmark::RegisterBenchmark("binary/write_1thread", BM_BinaryWrite1Thread),
          benchmark::RegisterBenchmark("binary/write_zlib1", BM_BinaryWriteZlib1),
          benchmark::RegisterBenchmark("binary/write_zlib1_1thread", BM_BinaryWriteZlib1OneThread),
          benchmark::RegisterBenchmark("binary/write_zlib6", BM_BinaryWriteZlib6),
          benchmark::RegisterBenchmark("ref/write_via_messages", BM_WriteViaMessages),
          benchmark::RegisterBenchmark("ref/pugixml_parse", BM_BarePugixmlParse),
          benchmark::RegisterBenchmark("ref/protobuf_parse", BM_BareProtobufParse),
          benchmark::RegisterBenchmark("ref/compress2_level1", BM_Compress2),
          benchmark::RegisterBenchmark("ref/crc32", BM_Crc32)})
        b->Unit(benchmark::kMillisecond)->UseRealTime();  // the writers may use several threads
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
