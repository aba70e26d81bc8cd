// SPDX-License-Identifier: MIT
// Model -> payload (spec 10.4), written straight to wire bytes in the canonical order of
// spec 10.5.6: no message tree is built. Every field of the model is written, whatever the
// cell's kind, so that the binary encoding holds every document the model can hold; fields
// equal to the model's default are omitted (proto3).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <exception>
#include <system_error>
#include <thread>

#include "binary/codec.hpp"
#include "binary/decimal.hpp"
#include "binary/encoder.hpp"
#include "binary/time_index.hpp"

namespace vac::binary {

namespace {

using wire::kFixed64;
using wire::kLen;
using wire::kVarint;

// A double of a oneof `dec`/`raw` pair: omitted when it is the default (bit for bit), else
// the decimal code or the raw bits. A oneof member is written even when it is 0.
// `guess`: the scale at which to look for the decimal code first (encodeScalar), kept per
// field by a writer of many cells.
void scalar(Encoder& e, std::uint32_t dec, std::uint32_t raw, double v, double def, unsigned& guess) {
    if (sameBits(v, def)) return;
    std::uint64_t code = 0;
    if (encodeScalar(v, code, guess)) e.varintAlways(dec, code);
    else e.doubleField(raw, v);
}
void scalar(Encoder& e, std::uint32_t dec, std::uint32_t raw, double v, double def) {
    unsigned guess = 0;
    scalar(e, dec, raw, v, def, guess);
}

// A colour: four decimal codes (packed `dec`) or, when one channel has none, four doubles.
void color(Encoder& e, std::uint32_t dec, std::uint32_t raw, const Color& c, const Color& def, unsigned& guess) {
    if (c == def) return;
    const double v[4] = {c.r, c.g, c.b, c.a};
    std::uint64_t codes[4];
    for (int i = 0; i < 4; ++i)
        if (!encodeScalar(v[i], codes[i], guess)) {
            e.packedDoubles(raw, v, 4, 1);
            return;
        }
    e.packedVarints(dec, codes, codes + 4, [](std::uint64_t x) { return x; });
}
void color(Encoder& e, std::uint32_t dec, std::uint32_t raw, const Color& c, const Color& def) {
    unsigned guess = 0;
    color(e, dec, raw, c, def, guess);
}

void extras(Encoder& e, const Extras& x) {
    if (x.empty()) return;
    const std::size_t m = e.begin(15);
    for (const ExtraAttribute& a : x.attributes) {
        const std::size_t am = e.begin(1);
        e.bytesField(1, a.name);
        e.bytesField(2, a.value);
        e.end(am);
    }
    for (const std::string& s : x.elements) e.bytesElement(2, s);
    e.end(m);
}

std::uint64_t halfedgeCode(const Halfedge& h) {
    return (static_cast<std::uint64_t>(h.edge) << 1) | (h.forward ? 0u : 1u);
}

void path(Encoder& e, std::uint32_t field, const Path& p) {
    const std::size_t m = e.begin(field);
    e.packedVarints(1, p.halfedges.begin(), p.halfedges.end(), halfedgeCode);
    e.varintField(2, p.vertex);
    e.end(m);
}

void cycle(Encoder& e, std::uint32_t field, const Cycle& c) {
    const std::size_t m = e.begin(field);
    e.packedVarints(1, c.halfedges.begin(), c.halfedges.end(), halfedgeCode);
    e.varintField(2, c.vertex);
    scalar(e, 3, 4, c.s0, 0.0);
    e.end(m);
}

std::uint64_t same(std::uint64_t v) { return v; }

const Color kBlack;

// A curve (spec 10.4.2): per coordinate a Numbers whose decimal deltas go to the layer's
// `curve_deltas` (`deltas`), in the order the key edges and their sequences are written.
class CurveWriter {
public:
    explicit CurveWriter(Encoder& deltas) : deltas_(deltas) {}

    // Fields 7, 8, 9 (curve_x, curve_y, curve_width) of a KeyEdge; `samples` is the caller's.
    // False for a value that is not finite (checkWritable leaves curves to the encoder, which
    // meets every value anyway: only a sequence without a decimal coding can hold one).
    bool put(Encoder& e, const std::vector<Sample>& curve) {
        const std::size_t n = curve.size(), stride = sizeof(Sample) / sizeof(double);
        std::size_t zeros[3] = {0, 0, 0};
        for (int j = 0; j < 3; ++j) {
            decimal_[j] = encodeSequence(&curve[0].x + j, n, stride, code_[j], scratch_);
            zeros[j] = decimal_[j] ? code_[j].zeros : 0;
        }
        keepZerosBack(n, zeros);
        for (int j = 0; j < 3; ++j) {
            const SequenceCode& c = code_[j];
            const std::uint32_t field = 7 + static_cast<std::uint32_t>(j);
            if (!decimal_[j]) {
                for (std::size_t i = 0; i < n; ++i)
                    if (!std::isfinite((&curve[0].x)[j + i * stride])) return false;
                const std::size_t m = e.begin(field);
                e.packedDoubles(3, &curve[0].x + j, n, stride);
                e.end(m);
                continue;
            }
            const std::size_t left = zeros[j];
            char* p = deltas_.room(10 * (n - left) + 1);  // + 1: putVarintPadded's byte
            forEachDelta(c, n - left, [&p](std::int64_t d) { p = putVarintPadded(p, zigzag(d)); });
            deltas_.advance(p);
            // An absent Numbers is scale 0, order 0, nothing left out: the message is omitted.
            if (!c.scale && !c.order && !left && c.exceptionIndex.empty()) continue;
            const std::size_t m = e.begin(field);
            e.varintField(1, c.scale);
            e.varintField(4, c.order);
            if (left) e.varintField(6, n - left);
            e.packedVarints(7, c.exceptionIndex.begin(), c.exceptionIndex.end(), same);
            e.packedVarints(8, c.exceptionValue.begin(), c.exceptionValue.end(), same);
            e.end(m);
        }
        return true;
    }

private:
    static std::uint64_t zigzag(std::int64_t v) {
        return (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
    }
    Encoder& deltas_;
    SequenceCode code_[3];
    bool decimal_[3] = {};
    std::vector<std::int64_t> scratch_;
};

// Asks for the first bytes of the next curve while this one is coded: each curve is an
// allocation of its own, which the processor's own prefetching cannot foresee.
void prefetchCurve(const std::vector<Sample>& curve) {
    const char* p = reinterpret_cast<const char*>(curve.data());
    const std::size_t bytes = std::min<std::size_t>(curve.size() * sizeof(Sample), 1024);
    for (std::size_t at = 0; at < bytes; at += 64) __builtin_prefetch(p + at);
}

// The same for the lists of an inbetween edge a few cells ahead (each its own allocation).
void prefetchLists(const InbetweenEdge& c) {
    __builtin_prefetch(c.beforePath.halfedges.data());
    __builtin_prefetch(c.afterPath.halfedges.data());
    __builtin_prefetch(c.start.vertices.data());
    __builtin_prefetch(c.end.vertices.data());
}

// The cells [from[k], to[k]) of each kind slot k, in the Layer's field order (spec 10.4).
struct CellWriter {
    Encoder& e;
    CurveWriter curves;
    std::vector<std::uint64_t> nodes;
    std::string& error;
    unsigned timeScale = 0, positionScale = 0, colorScale = 0;  // encodeScalar's guesses

    void keyVertex(const KeyVertex& c) {
        const std::size_t m = e.begin(4);
        e.varintField(1, c.id);
        scalar(e, 2, 3, c.time, 0.0, timeScale);
        scalar(e, 4, 5, c.position.x, 0.0, positionScale);
        scalar(e, 6, 7, c.position.y, 0.0, positionScale);
        color(e, 8, 9, c.color, kBlack, colorScale);
        extras(e, c.extras);
        e.end(m);
    }
    bool keyEdge(const KeyEdge& c) {
        const std::size_t m = e.begin(5);
        e.varintField(1, c.id);
        scalar(e, 2, 3, c.time, 0.0, timeScale);
        e.varintField(4, c.closed);
        e.varintField(5, c.start);
        e.varintField(6, c.end);
        if (!c.curve.empty() && !curves.put(e, c.curve)) {
            error = "key edge " + std::to_string(c.id) + ": a curve value is not finite";
            return false;
        }
        color(e, 10, 11, c.color, kBlack, colorScale);
        e.varintField(12, c.curve.size());
        extras(e, c.extras);
        e.end(m);
        return true;
    }
    void keyFace(const KeyFace& c) {
        const std::size_t m = e.begin(6);
        e.varintField(1, c.id);
        scalar(e, 2, 3, c.time, 0.0, timeScale);
        for (const Cycle& cy : c.cycles) cycle(e, 4, cy);
        e.enumField(5, static_cast<int>(c.winding));
        color(e, 6, 7, c.color, kBlack, colorScale);
        extras(e, c.extras);
        e.end(m);
    }
    void inbetweenVertex(const InbetweenVertex& c) {
        const std::size_t m = e.begin(7);
        e.varintField(1, c.id);
        e.varintField(2, c.before);
        e.varintField(3, c.after);
        color(e, 4, 5, c.color, kBlack, colorScale);
        extras(e, c.extras);
        e.end(m);
    }
    void inbetweenEdge(const InbetweenEdge& c) {
        const Path none;
        const Cycle noCycle;
        const std::size_t m = e.begin(8);
        e.varintField(1, c.id);
        e.varintField(2, c.closed);
        if (!(c.beforePath == none)) path(e, 3, c.beforePath);
        if (!(c.afterPath == none)) path(e, 4, c.afterPath);
        e.packedVarints(5, c.start.vertices.begin(), c.start.vertices.end(), same);
        e.packedVarints(6, c.end.vertices.begin(), c.end.vertices.end(), same);
        if (!(c.beforeCycle == noCycle)) cycle(e, 7, c.beforeCycle);
        if (!(c.afterCycle == noCycle)) cycle(e, 8, c.afterCycle);
        color(e, 9, 10, c.color, kBlack, colorScale);
        extras(e, c.extras);
        e.end(m);
    }
    bool inbetweenFace(const InbetweenFace& c) {
        const std::size_t m = e.begin(9);
        e.varintField(1, c.id);
        e.packedVarints(2, c.beforeFaces.begin(), c.beforeFaces.end(), same);
        e.packedVarints(3, c.afterFaces.begin(), c.afterFaces.end(), same);
        for (const AnimatedCycle& ac : c.cycles) {
            nodes.clear();
            std::uint32_t previous = ~std::uint32_t{0};  // so that the first gap is the label
            for (const AnimatedCycleNode& n : ac.nodes) {
                if (static_cast<unsigned>(n.orientation) > 2) {
                    error = "an animated-cycle node has an orientation (" +
                            std::to_string(static_cast<unsigned>(n.orientation)) + ") the format does not define";
                    return false;
                }
                // Label gaps (mod 2^32) with the orientation; links as label + 1 (mod 2^32):
                // kNullLabel becomes 0 (spec 10.4.3).
                const std::uint32_t gap = n.label - previous - 1u;
                previous = n.label;
                const std::uint64_t v[6] = {std::uint64_t{gap} * 3 + static_cast<std::uint64_t>(n.orientation),
                                            n.cell,
                                            n.previous + 1u,
                                            n.next + 1u,
                                            n.before + 1u,
                                            n.after + 1u};
                nodes.insert(nodes.end(), v, v + 6);
            }
            const std::size_t cm = e.begin(4);
            e.packedVarints(2, nodes.begin(), nodes.end(), same);
            e.end(cm);
        }
        e.enumField(5, static_cast<int>(c.winding));
        color(e, 6, 7, c.color, kBlack, colorScale);
        extras(e, c.extras);
        e.end(m);
        return true;
    }

    bool cells(const Layer& l, const CellRange& r) {
        for (std::size_t i = r.from[0]; i < r.to[0]; ++i) keyVertex(l.keyVertices[i]);
        for (std::size_t i = r.from[1]; i < r.to[1]; ++i) {
            if (i + 1 < r.to[1]) prefetchCurve(l.keyEdges[i + 1].curve);
            if (!keyEdge(l.keyEdges[i])) return false;
        }
        for (std::size_t i = r.from[2]; i < r.to[2]; ++i) keyFace(l.keyFaces[i]);
        for (std::size_t i = r.from[3]; i < r.to[3]; ++i) inbetweenVertex(l.inbetweenVertices[i]);
        for (std::size_t i = r.from[4]; i < r.to[4]; ++i) {
            if (i + 2 < r.to[4]) prefetchLists(l.inbetweenEdges[i + 2]);
            inbetweenEdge(l.inbetweenEdges[i]);
        }
        for (std::size_t i = r.from[5]; i < r.to[5]; ++i)
            if (!inbetweenFace(l.inbetweenFaces[i])) return false;
        return true;
    }
};

// Bytes to reserve for a layer's payload (or only its curve deltas): more than most layers
// need (samples take 3-4 bytes on typical drawings), as reserving costs no memory until used.
std::size_t reserveFor(const Layer& l, bool cells = true) {
    std::size_t samples = 0;
    for (const KeyEdge& c : l.keyEdges) samples += c.curve.size();
    return 8 * samples + (cells ? 48 * l.cellCount() : 0);
}

bool order(Encoder& e, const Layer& l, std::string& error) {
    PerKind<std::uint32_t> next;
    bool implicit = true;
    for (CellRef r : l.order) {
        if (!isCellKind(r.kind)) {
            error = "the depth order holds a cell kind (" + std::to_string(static_cast<unsigned>(r.kind)) +
                    ") the format does not define";
            return false;
        }
        implicit = implicit && r.index == next[r.kind];
        ++next[r.kind];
    }
    e.packedVarints(10, l.order.begin(), l.order.end(), [](CellRef r) { return static_cast<std::uint64_t>(r.kind); });
    if (!implicit)
        e.packedVarints(11, l.order.begin(), l.order.end(), [](CellRef r) { return std::uint64_t{r.index}; });
    return true;
}

void background(Encoder& e, const Background& b) {
    const Background def;
    const std::size_t m = e.begin(3);
    color(e, 1, 2, b.color, def.color);
    e.bytesField(3, b.image);
    scalar(e, 4, 5, b.position.x, def.position.x);
    scalar(e, 6, 7, b.position.y, def.position.y);
    e.varintField(8, !b.cover);
    scalar(e, 9, 10, b.size.x, def.size.x);
    scalar(e, 11, 12, b.size.y, def.size.y);
    e.enumField(13, static_cast<int>(b.repeat));
    // opacity_dec is field 14 and opacity_raw field 16, after extras (15): field order.
    std::uint64_t code = 0;
    const bool opacityDecimal = !sameBits(b.opacity, def.opacity) && encodeScalar(b.opacity, code);
    if (opacityDecimal) e.varintAlways(14, code);
    extras(e, b.extras);
    if (!sameBits(b.opacity, def.opacity) && !opacityDecimal) e.doubleField(16, b.opacity);
    e.varintField(17, !b.hold);
    e.end(m);
}

// Every cell of a layer.
CellRange allCells(const Layer& l) {
    CellRange all;
    all.to[0] = l.keyVertices.size();
    all.to[1] = l.keyEdges.size();
    all.to[2] = l.keyFaces.size();
    all.to[3] = l.inbetweenVertices.size();
    all.to[4] = l.inbetweenEdges.size();
    all.to[5] = l.inbetweenFaces.size();
    return all;
}

// The cells of a layer cut into `parts` ranges that follow each other in the Layer's field
// order, of about equal work: a cell costs about as much as 8 curve values.
std::vector<CellRange> splitCells(const Layer& l, unsigned parts) {
    const CellRange all = allCells(l);
    auto weight = [&](int kind, std::size_t i) {
        return kind == 1 ? 8 + 3 * l.keyEdges[i].curve.size() : std::size_t{8};
    };
    std::size_t total = 0;
    for (int kind = 0; kind < 6; ++kind)
        for (std::size_t i = 0; i < all.to[kind]; ++i) total += weight(kind, i);
    std::vector<CellRange> ranges(parts);
    std::size_t done = 0;
    unsigned part = 0;
    // Every range starts as [0, 0) in each kind: empty, and the current part takes a kind from
    // its first cell.
    for (int kind = 0; kind < 6; ++kind) {
        for (std::size_t i = 0; i < all.to[kind]; ++i) {
            // Part p ends where the work done reaches (p + 1) / parts of the total.
            while (part + 1 < parts && done * parts >= (part + 1) * total) {
                ranges[part].to[kind] = i;
                ++part;
                ranges[part].from[kind] = i;
            }
            done += weight(kind, i);
        }
        ranges[part].to[kind] = all.to[kind];
    }
    return ranges;
}

// The cells of a layer with their curve deltas, as one thread writes them: the first range
// into `w` (and `deltas`), each other range by its own thread into its own strings, appended
// in order once every thread has ended. Each range's cells and deltas follow those of the
// range before, so the bytes do not depend on the thread count. An exception in a thread is
// thrown again here, after every thread has ended.
bool cellsInParallel(CellWriter& w, Encoder& deltas, const Layer& l, unsigned threads) {
    const std::vector<CellRange> ranges = splitCells(l, threads);
    struct Part {
        std::string cells, deltas, error;
        bool ok = true;
        std::exception_ptr thrown;
    };
    std::vector<Part> parts(ranges.size());
    auto encodePart = [&](std::size_t k) {
        Part& part = parts[k];
        try {
            const CellRange& r = ranges[k];
            std::size_t cellCount = 0, samples = 0;
            for (int kind = 0; kind < 6; ++kind) cellCount += r.to[kind] - r.from[kind];
            for (std::size_t i = r.from[1]; i < r.to[1]; ++i) samples += l.keyEdges[i].curve.size();
            part.cells.reserve(48 * cellCount);  // as reserveFor(): touched only as written
            part.deltas.reserve(8 * samples);
            Encoder cells(part.cells, 0), partDeltas(part.deltas, 0);
            CellWriter pw{cells, CurveWriter(partDeltas), {}, part.error};
            part.ok = pw.cells(l, ranges[k]);
            cells.finish();
            partDeltas.finish();
        } catch (...) {
            part.thrown = std::current_exception();
        }
    };
    std::vector<std::thread> running;
    running.reserve(ranges.size());
    auto joinAll = [&running] {
        for (std::thread& t : running) t.join();
    };
    for (std::size_t k = 1; k < ranges.size(); ++k) {
        try {
            running.emplace_back(encodePart, k);
        } catch (const std::system_error&) {
            encodePart(k);  // no thread to be had: the caller does this range too
        } catch (...) {
            joinAll();  // a thread left running would end the program when destroyed
            throw;
        }
    }
    bool first = false;  // the first range straight into the layer's strings
    std::exception_ptr thrown;
    try {
        first = w.cells(l, ranges[0]);
    } catch (...) {
        thrown = std::current_exception();
    }
    joinAll();
    if (thrown) std::rethrow_exception(thrown);
    if (!first) return false;
    for (std::size_t k = 1; k < parts.size(); ++k) {
        Part& part = parts[k];
        if (part.thrown) std::rethrow_exception(part.thrown);
        if (!part.ok) {
            w.error = part.error;
            return false;
        }
        w.e.bytes(part.cells);
        deltas.bytes(part.deltas);
    }
    return true;
}

// With WriteOptions::threads automatic (0), layers of fewer cells are encoded by the calling
// thread alone: below it, starting threads costs about what they save.
constexpr std::size_t kParallelMinCells = 16384;

// The threads that encode the cells of `l` for WriteOptions::threads = `requested`: that many
// (at most one a cell), or for 0 one per core on a layer of kParallelMinCells cells or more.
unsigned encoderThreads(const Layer& l, unsigned requested) {
    if (requested != 0)
        return static_cast<unsigned>(std::min<std::size_t>(requested, std::max<std::size_t>(l.cellCount(), 1)));
    if (l.cellCount() < kParallelMinCells) return 1;
    const unsigned cores = std::thread::hardware_concurrency();
    return cores ? cores : 1;
}

}  // namespace

bool encodeLayer(Encoder& e, const Layer& l, const std::vector<CellRange>* chunks, std::vector<EncodedChunk>* placed,
                 std::string& error, unsigned threads) {
    std::string deltaBytes;
    deltaBytes.reserve(chunks ? 0 : reserveFor(l, false));
    Encoder deltas(deltaBytes, 0);
    CellWriter w{e, CurveWriter(deltas), {}, error};
    const std::size_t m = e.begin(4);
    e.bytesField(1, l.name);
    e.varintField(2, !l.visible);
    if (l.background) background(e, *l.background);
    if (!chunks) {
        const unsigned n = encoderThreads(l, threads);
        if (!(n > 1 ? cellsInParallel(w, deltas, l, n) : w.cells(l, allCells(l))) || !order(e, l, error)) return false;
        e.lengthField(12, deltas.view());
    } else {
        // Chunks (spec 10.9): each one the cells of its ranges, then their curve deltas.
        for (const CellRange& r : *chunks) {
            EncodedChunk c;
            c.begin = e.size();
            if (!w.cells(l, r)) return false;
            e.lengthField(12, deltas.view());
            deltas.clear();
            c.end = e.size();
            placed->push_back(c);
        }
        if (!order(e, l, error)) return false;
    }
    extras(e, l.extras);
    const std::size_t before = e.size();
    e.end(m);
    if (placed)  // a long length moved the layer's bytes up
        for (EncodedChunk& c : *placed) c.begin += e.size() - before, c.end += e.size() - before;
    return true;
}

void encodeDocumentHead(Encoder& e, const Document& doc) {
    for (const MetaEntry& x : doc.meta) {
        const std::size_t m = e.begin(1);
        e.bytesField(1, x.key);
        e.bytesField(2, x.value);
        e.end(m);
    }
    if (doc.playback) {
        const Playback& p = *doc.playback;
        const Playback def;
        const std::size_t m = e.begin(2);
        scalar(e, 1, 2, p.start, def.start);
        scalar(e, 3, 4, p.end, def.end);
        scalar(e, 5, 6, p.fps, def.fps);
        e.enumField(7, static_cast<int>(p.mode));
        e.varintField(8, p.subframes);
        extras(e, p.extras);
        e.end(m);
    }
    if (doc.canvas) {
        const Canvas& c = *doc.canvas;
        const std::size_t m = e.begin(3);
        scalar(e, 1, 2, c.x, 0.0);
        scalar(e, 3, 4, c.y, 0.0);
        scalar(e, 5, 6, c.width, 0.0);
        scalar(e, 7, 8, c.height, 0.0);
        extras(e, c.extras);
        e.end(m);
    }
}

void encodeDocumentTail(Encoder& e, const Document& doc) { extras(e, doc.extras); }

bool encodePayload(const Document& doc, std::size_t indexChunkCells, unsigned threads, std::string& out,
                   std::string& error) {
    const std::size_t base = out.size();
    // Capacity for a large payload up front (the Encoder touches it only as it writes):
    // growing copies what is written so far.
    std::size_t estimate = 4096;
    for (const Layer& l : doc.layers) estimate += reserveFor(l);
    out.reserve(base + estimate);
    Encoder e(out, base);
    encodeDocumentHead(e, doc);
    std::vector<IndexEntry> index;
    for (std::size_t li = 0; li < doc.layers.size(); ++li) {
        const Layer& l = doc.layers[li];
        if (!indexChunkCells) {
            if (!encodeLayer(e, l, nullptr, nullptr, error, threads)) return false;
            continue;
        }
        std::vector<CellRange> ranges;
        std::vector<IndexEntry> entries;
        std::vector<EncodedChunk> placed;
        planChunks(l, indexChunkCells, ranges, entries);
        if (!encodeLayer(e, l, &ranges, &placed, error, 1)) return false;
        for (std::size_t j = 0; j < entries.size(); ++j) {
            entries[j].layer = li;
            entries[j].offset = placed[j].begin - base;
            entries[j].length = placed[j].end - placed[j].begin;
            index.push_back(entries[j]);
        }
    }
    encodeTable(e, index);  // field 6: after the layers, before the extras
    encodeDocumentTail(e, doc);
    e.finish();
    return true;
}

}  // namespace vac::binary
