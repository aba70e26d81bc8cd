// SPDX-License-Identifier: MIT
// BinaryRangeReader (spec 10.9.5, 10.9.6): the chunks a time range needs are copied, with
// their layers' other fields and the depth order restricted to them, into a smaller payload
// that the direct decoder reads as any other; the result is then checked against the index.
#include "vac/binary_index.hpp"

#include <algorithm>
#include <array>

#include "binary/check.hpp"
#include "binary/codec.hpp"
#include "binary/container.hpp"
#include "binary/encoder.hpp"
#include "binary/time_index.hpp"
#include "binary/wire.hpp"
#include "util/platform.hpp"
#include "vac/binary.hpp"
#include "vac/query.hpp"
#include "vac/version.hpp"

namespace vac {

using namespace binary;

namespace {

using Byte = unsigned char;

// A run of bytes of a payload, tag included.
struct Piece {
    std::uint64_t begin = 0, end = 0;
};

// Per layer: its fields other than cells, curve deltas and the depth order, and the order's
// fields (10 and 11), as pieces of the payload.
struct LayerParts {
    std::vector<Piece> other, kinds, indices;
    std::vector<std::size_t> entries;  // its index entries, in payload order
};

// Splits the fields of [b, e) of the payload into `parts`.
void split(std::string_view payload, std::uint64_t b, std::uint64_t e, LayerParts& parts) {
    WireError err;
    const auto* base = reinterpret_cast<const Byte*>(payload.data());
    wire::fields(payload.substr(b, e - b), 0, "", err,
                 [&](std::uint64_t f, unsigned, const Byte*, const Byte* end, std::uint64_t at) {
                     const Piece p{b + at, static_cast<std::uint64_t>(end - base)};
                     (f == 10 ? parts.kinds : f == 11 ? parts.indices : parts.other).push_back(p);
                     return true;
                 });
}

// The values of a repeated varint field given as pieces, one at a time, and how many there are.
class ValueCursor {
public:
    ValueCursor(std::string_view payload, const std::vector<Piece>& pieces) : payload_(payload), pieces_(pieces) {}
    bool next(std::uint64_t& v) {
        for (;;) {
            if (p_ < e_) {
                if (wire::varint(p_, e_, v)) return true;
                p_ = e_;
            }
            if (piece_ >= pieces_.size()) return false;
            open(pieces_[piece_++]);
            if (single_) {
                single_ = false;
                if (wire::varint(p_, e_, v)) {
                    p_ = e_;
                    return true;
                }
            }
        }
    }
    std::size_t count() const {
        std::size_t n = 0;
        ValueCursor c(payload_, pieces_);
        for (std::uint64_t v = 0; c.next(v);) ++n;
        return n;
    }

private:
    void open(const Piece& p) {
        p_ = reinterpret_cast<const Byte*>(payload_.data()) + p.begin;
        e_ = reinterpret_cast<const Byte*>(payload_.data()) + p.end;
        std::uint64_t tag = 0, n = 0;
        wire::varint(p_, e_, tag);
        single_ = (tag & 7) == wire::kVarint;
        if (!single_ && ((tag & 7) != wire::kLen || !wire::varint(p_, e_, n))) p_ = e_;
    }
    std::string_view payload_;
    const std::vector<Piece>& pieces_;
    std::size_t piece_ = 0;
    const Byte* p_ = nullptr;
    const Byte* e_ = nullptr;
    bool single_ = false;
};

void appendVarint(std::string& s, std::uint64_t v) {
    char buf[10];
    s.append(buf, static_cast<std::size_t>(putVarint(buf, v) - buf));
}

// The ids a cell references (spec 3.2), resolved or not, each with the kind slots it may
// name (bit k for kCellKinds[k]).
enum : unsigned { kKV = 1, kKE = 2, kKF = 4, kIV = 8, kIE = 16 };

template <class F>
void referencedIds(const Layer& l, CellRef r, F&& f) {
    auto path = [&](const std::vector<Halfedge>& hs, Id vertex) {
        for (const Halfedge& h : hs) f(h.edge, kKE);
        if (hs.empty()) f(vertex, kKV);
    };
    switch (r.kind) {
        case CellKind::KeyVertex: break;
        case CellKind::KeyEdge: {
            const KeyEdge& c = l.keyEdges[r.index];
            if (!c.closed) f(c.start, kKV), f(c.end, kKV);
            break;
        }
        case CellKind::KeyFace:
            for (const Cycle& cy : l.keyFaces[r.index].cycles) path(cy.halfedges, cy.vertex);
            break;
        case CellKind::InbetweenVertex:
            f(l.inbetweenVertices[r.index].before, kKV), f(l.inbetweenVertices[r.index].after, kKV);
            break;
        case CellKind::InbetweenEdge: {
            const InbetweenEdge& c = l.inbetweenEdges[r.index];
            if (c.closed) {
                path(c.beforeCycle.halfedges, c.beforeCycle.vertex);
                path(c.afterCycle.halfedges, c.afterCycle.vertex);
            } else {
                path(c.beforePath.halfedges, c.beforePath.vertex);
                path(c.afterPath.halfedges, c.afterPath.vertex);
                for (Id v : c.start.vertices) f(v, kKV | kIV);
                for (Id v : c.end.vertices) f(v, kKV | kIV);
            }
            break;
        }
        case CellKind::InbetweenFace: {
            const InbetweenFace& c = l.inbetweenFaces[r.index];
            for (Id id : c.beforeFaces) f(id, kKF);
            for (Id id : c.afterFaces) f(id, kKF);
            for (const AnimatedCycle& ac : c.cycles)
                for (const AnimatedCycleNode& n : ac.nodes) f(n.cell, kKV | kKE | kIV | kIE);
            break;
        }
    }
}

}  // namespace

struct BinaryRangeReader::Impl {
    util::MappedFile file;
    std::string_view bytes, payload;
    ReadOptions options;
    Header header;
    bool indexed = false;
    std::vector<IndexEntry> entries;
    std::vector<std::array<std::uint64_t, 6>> first;  // per entry: its layer's cells before it, per kind
    std::vector<TimeChunkInfo> infos;
    std::vector<Piece> documentFields;  // the top-level fields but layers and the index
    std::vector<LayerParts> layers;

    bool open(Diagnostics& diags);
    ReadResult decode(const std::vector<bool>& selected, Diagnostics& diags) const;
    ReadResult range(double t0, double t1, Diagnostics& diags) const;
    void fail(Diagnostics& diags, Code code, std::uint64_t offset, std::string path, std::string message) const {
        Location loc;
        loc.offset = offset;
        loc.path = path;
        diags.report(code, path + ": " + message, loc);
    }
};

bool BinaryRangeReader::Impl::open(Diagnostics& diags) {
    if (checkContainer(bytes, options.limits, false, diags, header) != ReadStatus::Ok) return false;
    if (header.compression != static_cast<std::uint32_t>(Compression::None)) return true;  // whole reads only
    payload = bytes.substr(kHeaderSize, static_cast<std::size_t>(header.storedLength));
    std::vector<LayerExtent> extents;
    std::string_view index;
    if (!topLevel(payload, extents, index)) return true;  // malformed: the whole read reports it
    if (!index.data()) return true;
    entries = parseIndex(index);
    std::size_t bad = 0;
    std::string why;
    const std::uint64_t indexAt = kHeaderSize + static_cast<std::uint64_t>(index.data() - payload.data());
    if (!checkEntries(payload, extents, entries, bad, why)) {
        fail(diags, Code::IndexRange, indexAt, "/time_index/chunks[" + std::to_string(bad) + "]", "the entry " + why);
        return false;
    }
    // The document's other fields, and each layer's parts outside its chunks.
    WireError err;
    const auto* base = reinterpret_cast<const Byte*>(payload.data());
    wire::fields(payload, 0, "", err, [&](std::uint64_t f, unsigned t, const Byte*, const Byte* end, std::uint64_t at) {
        if (!(t == wire::kLen && (f == 4 || f == kTimeIndexField)))
            documentFields.push_back({at, static_cast<std::uint64_t>(end - base)});
        return true;
    });
    layers.resize(extents.size());
    for (std::size_t i = 0; i < entries.size(); ++i) layers[entries[i].layer].entries.push_back(i);
    first.resize(entries.size());
    for (std::size_t li = 0; li < extents.size(); ++li) {
        LayerParts& parts = layers[li];
        if (parts.entries.empty()) {
            split(payload, extents[li].begin, extents[li].end, parts);
            continue;
        }
        const IndexEntry& a = entries[parts.entries.front()];
        const IndexEntry& z = entries[parts.entries.back()];
        split(payload, extents[li].begin, a.offset, parts);
        split(payload, z.offset + z.length, extents[li].end, parts);
        std::array<std::uint64_t, 6> before{};
        for (std::size_t i : parts.entries) {
            first[i] = before;
            for (int k = 0; k < 6; ++k) before[k] += entries[i].cells[k];
        }
    }
    for (const IndexEntry& x : entries)
        infos.push_back(
            {static_cast<std::size_t>(x.layer), x.start, x.end, kHeaderSize + x.offset, x.length, x.total()});
    indexed = true;
    return true;
}

ReadResult BinaryRangeReader::Impl::decode(const std::vector<bool>& selected, Diagnostics& diags) const {
    ReadResult r;
    r.sourceMap.binary = true;
    auto failed = [&](Code code, std::uint64_t offset, const std::string& path, const std::string& message) {
        fail(diags, code, offset, path, message);
        ReadResult bad;
        bad.status = ReadStatus::SyntaxError;
        return bad;
    };
    // The smaller payload, and where its pieces come from (for file offsets).
    std::string out;
    std::vector<std::pair<std::uint64_t, std::uint64_t>> from;  // (offset in `out`, payload offset)
    auto copy = [&](std::string& to, std::vector<std::pair<std::uint64_t, std::uint64_t>>& places, const Piece& p) {
        places.emplace_back(to.size(), p.begin);
        to.append(payload.data() + p.begin, static_cast<std::size_t>(p.end - p.begin));
    };
    for (const Piece& p : documentFields) copy(out, from, p);
    struct Run {
        std::uint64_t global, sub, count;
    };
    for (std::size_t li = 0; li < layers.size(); ++li) {
        const LayerParts& parts = layers[li];
        std::string body;
        std::vector<std::pair<std::uint64_t, std::uint64_t>> places;
        for (const Piece& p : parts.other) copy(body, places, p);
        // Selected chunks, after checking their bytes against their entries.
        std::array<std::vector<Run>, 6> runs;
        std::array<std::uint64_t, 6> sub{};
        for (std::size_t i : parts.entries) {
            if (!selected[i]) continue;
            const IndexEntry& x = entries[i];
            Code code = Code::IndexRange;
            std::string why;
            if (!checkChunk(payload.substr(x.offset, x.length), x, code, why))
                return failed(code, kHeaderSize + x.offset, "/time_index/chunks[" + std::to_string(i) + "]", why);
            copy(body, places, {x.offset, x.offset + x.length});
            for (int k = 0; k < 6; ++k) {
                runs[k].push_back({first[i][k], sub[k], x.cells[k]});
                sub[k] += x.cells[k];
            }
        }
        // The depth order restricted to the selected cells, in the same relative order: the
        // order's varints are streamed (a frame of a long animation keeps few of them).
        ValueCursor kinds(payload, parts.kinds), indices(payload, parts.indices);
        const bool explicitIndex = !parts.indices.empty() && indices.count() == kinds.count();
        std::uint64_t next[7] = {0, 0, 0, 0, 0, 0, 0};
        std::size_t at[6] = {0, 0, 0, 0, 0, 0};  // per kind, the run the last index fell in
        std::vector<std::uint64_t> keptKinds, keptIndices;
        for (std::uint64_t kind = 0; kinds.next(kind);) {
            std::uint64_t idx = 0;
            if (explicitIndex) indices.next(idx);
            kind &= 0xFFFFFFFFu;
            if (kind > 6 || kind == 3) continue;
            if (!explicitIndex) idx = next[kind]++;
            const int k = kindSlot(static_cast<CellKind>(kind));
            const auto& rk = runs[static_cast<std::size_t>(k)];
            std::size_t& run = at[k];
            if (run < rk.size() && idx >= rk[run].global) {  // mostly in order: move forward
                while (run + 1 < rk.size() && rk[run + 1].global <= idx) ++run;
            } else {
                auto it = std::upper_bound(rk.begin(), rk.end(), idx,
                                           [](std::uint64_t v, const Run& x) { return v < x.global; });
                if (it == rk.begin()) continue;
                run = static_cast<std::size_t>(it - rk.begin()) - 1;
            }
            if (run >= rk.size() || idx < rk[run].global || idx - rk[run].global >= rk[run].count) continue;
            keptKinds.push_back(kind);
            keptIndices.push_back(rk[run].sub + (idx - rk[run].global));
        }
        const std::size_t orderAt = body.size();
        Encoder e(body, body.size());
        e.packedVarints(10, keptKinds.begin(), keptKinds.end(), [](std::uint64_t v) { return v; });
        e.packedVarints(11, keptIndices.begin(), keptIndices.end(), [](std::uint64_t v) { return v; });
        e.finish();
        from.emplace_back(out.size(), ~std::uint64_t{0});  // the layer's tag: no place in the file
        out.push_back(static_cast<char>((4 << 3) | wire::kLen));
        appendVarint(out, body.size());
        for (const auto& pl : places) from.emplace_back(out.size() + pl.first, pl.second);
        from.emplace_back(out.size() + orderAt, ~std::uint64_t{0});  // the order: made here
        out += body;
    }
    // The file offset of an offset in `out` (the start of its piece for synthesised bytes).
    auto fileOffset = [&](std::uint64_t at) -> std::uint64_t {
        if (at == kNoOffset || at < kHeaderSize) return at;
        const std::uint64_t q = at - kHeaderSize;
        auto it = std::upper_bound(from.begin(), from.end(), std::make_pair(q, ~std::uint64_t{0}));
        if (it == from.begin()) return at;
        --it;
        return it->second == ~std::uint64_t{0} ? kNoOffset : kHeaderSize + it->second + (q - it->first);
    };

    Diagnostics local;
    const std::string_view view(out);
    const Scan scan = scanPayload(view, kHeaderSize, options.limits, r.sourceMap);
    if (scan.limited) return failed(scan.limit, fileOffset(kHeaderSize + scan.limitAt), "", scan.limitMessage);
    bool ok = scan.wellFormed;
    if (ok) {
        DecodeContext ctx{options, local, r, header.versionMinor > VAC_FORMAT_VERSION_MINOR, kHeaderSize, &scan.layers};
        ok = decodePayload(view, ctx);
    }
    if (!ok)
        return failed(Code::BadPayload, kHeaderSize, "",
                      "a chunk the range needs is not well-formed (read the file whole for where)");
    r.document.versionMajor = header.versionMajor;
    r.document.versionMinor = header.versionMinor;
    for (Diagnostic d : local.items()) {
        d.location.offset = fileOffset(d.location.offset);
        diags.add(std::move(d));
    }
    for (SourceMap::LayerMap& lm : r.sourceMap.layers) {
        lm.offset = fileOffset(lm.offset);
        for (CellKind kind : kCellKinds)
            for (std::uint64_t& at : lm.cells[kind]) at = fileOffset(at);
    }
    // The decoded cells against their entries (spec 10.9.6): ids, key times, needs.
    for (std::size_t li = 0; li < layers.size() && li < r.document.layers.size(); ++li) {
        const Layer& l = r.document.layers[li];
        std::vector<TimeSpan> own;
        std::vector<std::vector<std::size_t>> bounds;
        bool whole = true;  // the decoder kept every cell the entries count (else no check can align)
        for (int k = 0; k < 6; ++k) {
            std::uint64_t n = 0;
            for (std::size_t i : layers[li].entries) n += selected[i] ? entries[i].cells[k] : 0;
            whole = whole && n == l.count(kCellKinds[k]);
        }
        if (!whole) continue;
        const bool spans = ownSpans(l, own, bounds);
        std::vector<std::size_t> entryOf;  // flat cell -> entry
        std::size_t flat = 0;
        std::array<std::size_t, 6> at{};
        for (int k = 0; k < 6; ++k)
            for (std::size_t i : layers[li].entries) {
                if (!selected[i]) continue;
                const IndexEntry& x = entries[i];
                for (std::uint64_t j = 0; j < x.cells[k]; ++j, ++at[k], ++flat) {
                    entryOf.push_back(i);
                    const std::size_t c = at[k];
                    const Id id = l.idOf(CellRef{kCellKinds[k], static_cast<std::uint32_t>(c)});
                    const std::string where = "/time_index/chunks[" + std::to_string(i) + "]";
                    if (id < x.minId || id > x.maxId)
                        return failed(Code::IndexSpan, kHeaderSize + x.offset, where,
                                      "cell " + std::to_string(id) + " is outside the entry's id range [" +
                                          std::to_string(x.minId) + ", " + std::to_string(x.maxId) + "]");
                    if (spans && (own[flat].first < x.start || own[flat].last > x.end))
                        return failed(Code::IndexSpan, kHeaderSize + x.offset, where,
                                      "cell " + std::to_string(id) + " lives in [" + std::to_string(own[flat].first) +
                                          ", " + std::to_string(own[flat].last) + "], outside the entry's span [" +
                                          std::to_string(x.start) + ", " + std::to_string(x.end) + "]");
                }
            }
        if (!spans) continue;
        // A cell's boundary is needed whenever the cell lives (spec 10.9.4).
        for (std::size_t c = 0; c < bounds.size() && c < entryOf.size(); ++c)
            for (std::size_t d : bounds[c]) {
                const IndexEntry& x = entries[entryOf[d]];
                if (own[c].first < x.start || own[c].last > x.end)
                    return failed(Code::IndexSpan, kHeaderSize + x.offset,
                                  "/time_index/chunks[" + std::to_string(entryOf[d]) + "]",
                                  "the entry's span [" + std::to_string(x.start) + ", " + std::to_string(x.end) +
                                      "] misses [" + std::to_string(own[c].first) + ", " + std::to_string(own[c].last) +
                                      "], where a cell whose boundary holds one of its cells lives");
            }
    }
    return r;
}

ReadResult BinaryRangeReader::Impl::range(double t0, double t1, Diagnostics& diags) const {
    if (!indexed) return readBinary(bytes, options, diags);
    std::vector<bool> selected(entries.size());
    for (std::size_t i = 0; i < entries.size(); ++i) selected[i] = entries[i].start <= t1 && entries[i].end >= t0;
    for (;;) {
        Diagnostics attempt;
        ReadResult r = decode(selected, attempt);
        // References to cells of chunks not decoded yet: their chunks by id range (10.9.5).
        bool more = false;
        if (r.ok())
            for (std::size_t li = 0; li < r.document.layers.size(); ++li) {
                const Layer& l = r.document.layers[li];
                const IdIndex index(l);
                auto want = [&](Id id, unsigned kinds) {
                    if (index.find(id)) return;
                    for (std::size_t i : layers[li].entries) {
                        bool holds = false;  // a cell of a kind the reference may name
                        for (int k = 0; k < 6; ++k) holds = holds || ((kinds >> k & 1u) && entries[i].cells[k]);
                        if (holds && !selected[i] && entries[i].minId <= id && id <= entries[i].maxId) {
                            selected[i] = true;
                            more = true;
                        }
                    }
                };
                for (CellRef ref : cellsInDepthOrder(l)) referencedIds(l, ref, want);
            }
        if (!more) {
            for (const Diagnostic& d : attempt.items()) diags.add(d);
            return r;
        }
    }
}

BinaryRangeReader::BinaryRangeReader(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
BinaryRangeReader::~BinaryRangeReader() = default;

std::unique_ptr<BinaryRangeReader> BinaryRangeReader::open(const std::string& path, const ReadOptions& options,
                                                           Diagnostics& diags) {
    auto impl = std::make_unique<Impl>();
    std::string error;
    if (!impl->file.open(path, error)) {
        diags.report(Code::IoError, "cannot open " + path + ": " + error);
        return nullptr;
    }
    impl->bytes = impl->file.bytes();
    impl->options = options;
    if (!impl->open(diags)) return nullptr;
    return std::unique_ptr<BinaryRangeReader>(new BinaryRangeReader(std::move(impl)));
}

std::unique_ptr<BinaryRangeReader> BinaryRangeReader::fromBytes(std::string_view bytes, const ReadOptions& options,
                                                                Diagnostics& diags) {
    auto impl = std::make_unique<Impl>();
    impl->bytes = bytes;
    impl->options = options;
    if (!impl->open(diags)) return nullptr;
    return std::unique_ptr<BinaryRangeReader>(new BinaryRangeReader(std::move(impl)));
}

bool BinaryRangeReader::indexed() const { return impl_->indexed; }

bool BinaryRangeReader::checkIndex(Diagnostics& diags) const {
    if (!impl_->indexed) return true;
    Diagnostics all;  // the full reader checks the index against every cell
    const ReadResult r = readBinary(impl_->bytes, impl_->options, all);
    bool ok = r.ok();
    for (const Diagnostic& d : all.items()) {
        ok = ok && d.code != Code::IndexRange && d.code != Code::IndexSpan;
        if (d.code == Code::IndexRange || d.code == Code::IndexSpan || !r.ok()) diags.add(d);
    }
    return ok;
}
const std::vector<TimeChunkInfo>& BinaryRangeReader::chunks() const { return impl_->infos; }

ReadResult BinaryRangeReader::readRange(double t0, double t1, Diagnostics& diags) const {
    return impl_->range(t0, t1, diags);
}

bool BinaryRangeReader::sliceAt(double t, SliceResult& out, Diagnostics& diags) const {
    ReadResult r = impl_->range(t, t, diags);
    if (!r.ok()) return false;
    out = slice(r.document, t);
    return true;
}

bool BinaryRangeReader::frameAt(double t, Frame& out, Diagnostics& diags, const RenderOptions& options) const {
    ReadResult r = impl_->range(t, t, diags);
    if (!r.ok()) return false;
    out = vac::frameAt(r.document, t, options);
    return true;
}

ValidateSummary BinaryRangeReader::validateRange(double t0, double t1, const ValidateOptions& options,
                                                 Diagnostics& diags) const {
    ReadResult r = impl_->range(t0, t1, diags);
    if (!r.ok()) {
        ValidateSummary s;
        s.errors = diags.count(Severity::Fatal) + diags.count(Severity::Error);
        s.readerErrors = s.errors;
        if (s.errors == 0) s.errors = 1;
        s.warnings = diags.count(Severity::Warning);
        return s;
    }
    return validate(r.document, options, diags, &r.sourceMap);
}

}  // namespace vac
