// SPDX-License-Identifier: MIT
// BinaryRangeReader (spec 10.9.5, 10.9.6): the chunks a time range needs are copied, with
// their layers' other fields and the depth order restricted to them, into a smaller payload
// that the direct decoder reads as any other; the result is then checked against the index.
#include "vac/binary_index.hpp"

#include <algorithm>
#include <array>
#include <mutex>
#include <optional>
#include <unordered_set>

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
    std::size_t first = 0, last = 0;  // its index entries [first, last), in payload order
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
    // How many values next() gives: a packed piece eight bytes at a time (wire::countVarints),
    // a single value or a piece whose varints do not all decode one at a time.
    std::size_t count() const {
        std::size_t n = 0;
        ValueCursor c(payload_, pieces_);
        for (const Piece& piece : pieces_) {
            c.open(piece);
            std::size_t k = 0;
            if (!c.single_ && wire::countVarints(c.p_, c.e_, k)) {
                n += k;
                continue;
            }
            for (std::uint64_t v = 0; c.p_ < c.e_ && wire::varint(c.p_, c.e_, v);) {
                ++n;
                if (c.single_) break;
            }
        }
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

// Bytes of packed values that skipBlock() looks at together.
constexpr std::ptrdiff_t kBlock = 32;

// Calls f(v) for each value of a repeated varint field given as pieces, as ValueCursor reads
// them (a piece's values end at its first varint that does not decode), without its per-value
// calls: the depth order has one value per cell of the layer. Before each kBlock bytes of a
// packed piece, skip(p) may take them whole (it returns true when it did).
template <class F, class S>
void forEachValue(std::string_view payload, const std::vector<Piece>& pieces, F&& f, S&& skip) {
    const auto* base = reinterpret_cast<const Byte*>(payload.data());
    for (const Piece& piece : pieces) {
        const Byte* p = base + piece.begin;
        const Byte* e = base + piece.end;
        std::uint64_t tag = 0, v = 0;
        wire::varint(p, e, tag);
        const bool single = (tag & 7) == wire::kVarint;
        if (!single && ((tag & 7) != wire::kLen || !wire::varint(p, e, v))) continue;
        const Byte* oneByOne = p;  // values before it are read one at a time
        while (p < e) {
            if (!single && p >= oneByOne && e - p >= kBlock) {
                if (skip(p)) {
                    p += kBlock;
                    continue;
                }
                oneByOne = p + kBlock;
            }
            if (*p < 0x80) v = *p++;
            else if (!wire::varint(p, e, v)) break;
            f(v);  // one call site, so that f is inlined
            if (single) break;
        }
    }
}

// How many of the kBlock bytes at p are `value` (a one-byte varint), when every byte is a
// one-byte varint (high bit clear); eight bytes at a time: a byte b < 0x80 is zero exactly when
// b + 0x7f leaves its high bit clear.
std::uint64_t countByte(const std::uint64_t (&words)[kBlock / 8], unsigned value) {
    const std::uint64_t pattern = 0x0101010101010101ull * value;
    std::uint64_t zeros = 0;  // per byte lane: how many words have a zero there (at most 4)
    for (std::uint64_t w : words) zeros += (~((w ^ pattern) + 0x7f7f7f7f7f7f7f7full) & 0x8080808080808080ull) >> 7;
    return (zeros * 0x0101010101010101ull) >> 56;
}

// The selected cells of one kind of a layer: `count` cells from the layer's cell `global` are
// at `sub` in the range's array. Per kind, in increasing order of both.
struct Run {
    std::uint64_t global = 0, sub = 0, count = 0;
};
using Runs = std::array<std::vector<Run>, 6>;

// Where the indices of one kind stand against its runs: in [lo, hi) (run `sub` there), or past
// it and before `next`, the start of the following run: a depth order mostly in array order
// then costs two comparisons per entry.
struct Window {
    std::uint64_t lo = 0, hi = 0, sub = 0, next = 0;
};

// The window of the run that holds or precedes idx.
void locate(const std::vector<Run>& runs, std::uint64_t idx, Window& w) {
    auto it =
        std::upper_bound(runs.begin(), runs.end(), idx, [](std::uint64_t v, const Run& x) { return v < x.global; });
    w.next = it == runs.end() ? ~std::uint64_t{0} : it->global;
    if (it == runs.begin()) {
        w.lo = w.hi = w.sub = 0;
        return;
    }
    --it;
    w.lo = it->global, w.hi = it->global + it->count, w.sub = it->sub;
}

// The depth order of a layer restricted to the cells of `runs`, renumbered to the range's
// arrays, in the same relative order.
void restrictOrder(std::string_view payload, const LayerParts& parts, const Runs& runs,
                   std::vector<std::uint64_t>& keptKinds, std::vector<std::uint64_t>& keptIndices) {
    ValueCursor indices(payload, parts.indices);
    const bool explicitIndex = !parts.indices.empty() && indices.count() == ValueCursor(payload, parts.kinds).count();
    // Per kind: the next implied index, the window of its runs and, with order_index (indices
    // in any order, where windows would be searched at most entries), a bit per cell up to the
    // last one of its runs: set for the cells of the runs.
    struct PerValue {
        std::uint64_t next = 0;
        Window w;
        const std::vector<Run>* runs = nullptr;
        std::vector<std::uint64_t> decoded;
        bool has(std::uint64_t idx) const { return idx / 64 < decoded.size() && (decoded[idx / 64] >> (idx % 64) & 1); }
    };
    PerKind<PerValue> kinds;
    for (CellKind k : kCellKinds) {
        PerValue& v = kinds[k];
        v.runs = &runs[static_cast<std::size_t>(kindSlot(k))];
        locate(*v.runs, 0, v.w);
        if (!explicitIndex || v.runs->empty()) continue;
        v.decoded.assign((v.runs->back().global + v.runs->back().count + 63) / 64, 0);
        for (const Run& r : *v.runs)
            for (std::uint64_t i = r.global; i < r.global + r.count; ++i)
                v.decoded[i / 64] |= std::uint64_t{1} << (i % 64);
    }
    // Without order_index, a block of one-byte kinds none of whose implied indices is in a run
    // only moves the counters on: a range's cells are a small part of a long layer.
    auto skip = [&](const Byte* p) {
        if (explicitIndex) return false;
        std::uint64_t words[kBlock / 8], high = 0;
        for (int i = 0; i < kBlock / 8; ++i) high |= words[i] = wire::loadLittle64(p + 8 * i);
        if (high & 0x8080808080808080ull) return false;
        std::uint64_t n[6];
        for (int k = 0; k < 6; ++k) {
            n[k] = countByte(words, static_cast<unsigned>(kCellKinds[k]));
            const PerValue& v = kinds[kCellKinds[k]];
            if (n[k] && !(v.next >= v.w.hi && v.next + n[k] <= v.w.next)) return false;
        }
        for (int k = 0; k < 6; ++k) kinds[kCellKinds[k]].next += n[k];
        return true;
    };
    forEachValue(
        payload, parts.kinds,
        [&](std::uint64_t kind) {
            std::uint64_t idx = 0;
            if (explicitIndex) indices.next(idx);
            kind &= 0xFFFFFFFFu;
            if (kind > 6 || !isCellKind(static_cast<CellKind>(kind))) return;
            PerValue& v = kinds[static_cast<CellKind>(kind)];
            if (!explicitIndex) idx = v.next++;
            else if (!v.has(idx)) return;
            if (idx >= v.w.hi && idx < v.w.next) return;  // between two runs
            if (idx < v.w.lo || idx >= v.w.hi) locate(*v.runs, idx, v.w);
            if (idx < v.w.lo || idx >= v.w.hi) return;
            keptKinds.push_back(kind);
            keptIndices.push_back(v.w.sub + (idx - v.w.lo));
        },
        skip);
}

// Where the bytes of an assembled payload come from: (its offset, payload offset) pairs in
// increasing order, the payload offset kNoOffset for bytes made by the range reader.
class Places {
public:
    void add(std::uint64_t at, std::uint64_t from) { v_.emplace_back(at, from); }
    // The file offset of file offset `at` of the assembled file (the start of its piece for
    // bytes made here).
    std::uint64_t fileOffset(std::uint64_t at) const {
        if (at == kNoOffset || at < kHeaderSize) return at;
        const std::uint64_t q = at - kHeaderSize;
        auto it = std::upper_bound(v_.begin(), v_.end(), std::make_pair(q, kNoOffset));
        if (it == v_.begin()) return at;
        --it;
        return it->second == kNoOffset ? kNoOffset : kHeaderSize + it->second + (q - it->first);
    }

    template <class F>
    void forEach(F&& f) const {
        for (const auto& [at, from] : v_) f(at, from);
    }

private:
    std::vector<std::pair<std::uint64_t, std::uint64_t>> v_;
};

// Appends the bytes [p.begin, p.end) of the payload to `to`, noting where they come from.
void copyPiece(std::string_view payload, const Piece& p, std::string& to, Places& places) {
    places.add(to.size(), p.begin);
    to.append(payload.data() + p.begin, static_cast<std::size_t>(p.end - p.begin));
}

// A check of a range read that failed: it is reported and the read returns nothing.
struct Fault {
    Code code = Code::IndexSpan;
    std::uint64_t offset = kNoOffset;
    std::string path, message;
};

std::string interval(double a, double b) { return "[" + std::to_string(a) + ", " + std::to_string(b) + "]"; }

// The entries of one layer by id range, to find the chunks that may hold an id: sorted by
// min_id, with the largest max_id up to each (the search stops below it).
class IdRanges {
public:
    IdRanges(const Entries& entries, const LayerParts& layer) {
        v_.reserve(layer.last - layer.first);
        for (std::size_t i = layer.first; i < layer.last; ++i) {
            const IndexEntry x = entries[i];
            v_.push_back({x.minId, x.maxId, 0, i});
        }
        std::sort(v_.begin(), v_.end(), [](const Item& a, const Item& b) { return a.min < b.min; });
        std::uint64_t top = 0;
        for (Item& x : v_) x.upTo = top = std::max(top, x.max);
    }
    // Calls f(entry) for each entry whose id range holds id.
    template <class F>
    void find(std::uint64_t id, F&& f) const {
        auto it = std::upper_bound(v_.begin(), v_.end(), id, [](std::uint64_t v, const Item& x) { return v < x.min; });
        while (it != v_.begin() && (--it)->upTo >= id)
            if (it->max >= id) f(it->entry);
    }

private:
    struct Item {
        std::uint64_t min, max, upTo;
        std::size_t entry;
    };
    std::vector<Item> v_;
};

}  // namespace

struct BinaryRangeReader::Impl {
    util::MappedFile file;
    std::string_view bytes, payload;
    ReadOptions options;
    Header header;
    bool indexed = false;
    IndexBytes index;
    Entries entries;
    std::vector<LayerExtent> extents;
    mutable std::once_flag infosMade;  // chunks() makes them on its first call
    mutable std::vector<TimeChunkInfo> infos;
    // Made by prepare(): on opening for TimeChunk entries, on the first read for a table.
    mutable std::once_flag prepared;
    mutable std::optional<Fault> lie;           // the entries' fault, if any
    mutable std::vector<Piece> documentFields;  // the top-level fields but layers and the index
    mutable std::vector<LayerParts> layers;

    bool open(Diagnostics& diags);
    const std::optional<Fault>& prepare() const;
    void splitLayers() const;
    ReadResult range(double t0, double t1, Diagnostics& diags) const;
    bool selectReferenced(const Document& part, std::vector<std::unordered_set<Id>>& have, std::vector<bool>& selected,
                          std::vector<bool>& next, std::vector<IdRanges>& byId) const;
    ReadResult decode(const std::vector<bool>& selected, bool whole, Diagnostics& diags) const;
    std::optional<Fault> assembleLayer(std::size_t li, const std::vector<bool>& selected, bool withOrder,
                                       std::string& out, Places& places) const;
    bool decodeAssembled(std::string_view assembled, const Places& places, ReadResult& r, Diagnostics& diags,
                         std::optional<Fault>& fault) const;
    std::optional<Fault> checkCells(std::size_t li, const std::vector<bool>& selected, const Layer& l) const;
    void report(Diagnostics& diags, const Fault& f) const {
        Location loc;
        loc.offset = f.offset;
        loc.path = f.path;
        diags.report(f.code, f.path + ": " + f.message, loc);
    }
    // A read that met a fault: reported, and nothing in the document.
    ReadResult failed(Diagnostics& diags, const Fault& f) const {
        report(diags, f);
        ReadResult bad;
        bad.status = ReadStatus::SyntaxError;
        return bad;
    }
};

// Opening reads the header, finds the index among the top-level fields and, for a table,
// checks its size only (spec 10.9.6, first item): its cost does not grow with the entries.
bool BinaryRangeReader::Impl::open(Diagnostics& diags) {
    if (checkContainer(bytes, options.limits, false, diags, header) != ReadStatus::Ok) return false;
    if (header.compression != static_cast<std::uint32_t>(Compression::None)) return true;  // whole reads only
    payload = bytes.substr(kHeaderSize, static_cast<std::size_t>(header.storedLength));
    if (!topLevel(payload, extents, index)) return true;  // malformed: the whole read reports it
    if (!index.present()) return true;
    std::string why;
    if (!openEntries(index, entries, why)) {
        report(diags,
               {Code::IndexRange, kHeaderSize + static_cast<std::uint64_t>(index.bytes().data() - payload.data()),
                entryPath(index, entryNone), why});
        return false;
    }
    indexed = true;
    if (entries.fromTable()) return true;
    if (const std::optional<Fault>& f = prepare()) {
        report(diags, *f);
        return false;
    }
    return true;
}

// The checks of the entries that need all of them (spec 10.9.6, first item), then the
// document's and layers' fields outside the chunks; once.
const std::optional<Fault>& BinaryRangeReader::Impl::prepare() const {
    std::call_once(prepared, [this] {
        std::size_t bad = 0;
        std::string why;
        if (!checkEntries(payload, extents, entries, bad, why)) {
            lie =
                Fault{Code::IndexRange, kHeaderSize + static_cast<std::uint64_t>(index.bytes().data() - payload.data()),
                      entryPath(index, bad), "the entry " + why};
            return;
        }
        WireError err;
        const auto* base = reinterpret_cast<const Byte*>(payload.data());
        wire::fields(payload, 0, "", err,
                     [&](std::uint64_t f, unsigned t, const Byte*, const Byte* end, std::uint64_t at) {
                         if (!(t == wire::kLen && (f == 4 || f == kTimeIndexField || f == kTimeTableField)))
                             documentFields.push_back({at, static_cast<std::uint64_t>(end - base)});
                         return true;
                     });
        splitLayers();
    });
    return lie;
}

// Each layer's parts outside its chunks (checkEntries made sure no cell is there, and that
// the entries of a layer follow each other).
void BinaryRangeReader::Impl::splitLayers() const {
    layers.resize(extents.size());
    for (std::size_t i = entries.size(); i-- > 0;) {
        LayerParts& parts = layers[entries[i].layer];
        if (parts.last == 0) parts.last = i + 1;
        parts.first = i;
    }
    for (std::size_t li = 0; li < extents.size(); ++li) {
        LayerParts& parts = layers[li];
        if (parts.first == parts.last) {
            split(payload, extents[li].begin, extents[li].end, parts);
            continue;
        }
        const IndexEntry a = entries[parts.first];
        const IndexEntry z = entries[parts.last - 1];
        split(payload, extents[li].begin, a.offset, parts);
        split(payload, z.offset + z.length, extents[li].end, parts);
    }
}

// Layer li's message with its selected chunks (their bytes checked against their entries
// first) and, `withOrder`, the depth order restricted to their cells.
std::optional<Fault> BinaryRangeReader::Impl::assembleLayer(std::size_t li, const std::vector<bool>& selected,
                                                            bool withOrder, std::string& out, Places& places) const {
    const LayerParts& parts = layers[li];
    std::string body;
    Places inBody;
    for (const Piece& p : parts.other) copyPiece(payload, p, body, inBody);
    Runs runs;
    std::array<std::uint64_t, 6> before{}, sub{};  // the layer's cells before the entry; the range's
    for (std::size_t i = parts.first; i < parts.last; ++i) {
        const IndexEntry x = entries[i];
        if (selected[i]) {
            Code code = Code::IndexRange;
            std::string why;
            if (!checkChunk(payload.substr(x.offset, x.length), x, code, why))
                return Fault{code, kHeaderSize + x.offset, entryPath(index, i), why};
            copyPiece(payload, {x.offset, x.offset + x.length}, body, inBody);
            for (std::size_t k = 0; k < 6; ++k) {
                runs[k].push_back({before[k], sub[k], x.cells[k]});
                sub[k] += x.cells[k];
            }
        }
        for (std::size_t k = 0; k < 6; ++k) before[k] += x.cells[k];
    }
    std::vector<std::uint64_t> keptKinds, keptIndices;
    if (withOrder) restrictOrder(payload, parts, runs, keptKinds, keptIndices);
    const std::size_t orderAt = body.size();
    Encoder e(body, body.size());
    e.packedVarints(10, keptKinds.begin(), keptKinds.end(), [](std::uint64_t v) { return v; });
    e.packedVarints(11, keptIndices.begin(), keptIndices.end(), [](std::uint64_t v) { return v; });
    e.finish();
    places.add(out.size(), kNoOffset);  // the layer's tag: no place in the file
    out.push_back(static_cast<char>((4 << 3) | wire::kLen));
    appendVarint(out, body.size());
    inBody.add(orderAt, kNoOffset);  // the order: made here
    inBody.forEach([&](std::uint64_t at, std::uint64_t from) { places.add(out.size() + at, from); });
    out += body;
    return std::nullopt;
}

// The assembled payload through the first pass and the direct decoder, as readBinary reads
// any payload; diagnostics and the source map get file offsets. False with `fault` set when
// it cannot be read.
bool BinaryRangeReader::Impl::decodeAssembled(std::string_view assembled, const Places& places, ReadResult& r,
                                              Diagnostics& diags, std::optional<Fault>& fault) const {
    Diagnostics local;
    const Scan scan = scanPayload(assembled, kHeaderSize, options.limits, r.sourceMap);
    if (scan.limited) {
        fault = Fault{scan.limit, places.fileOffset(kHeaderSize + scan.limitAt), "", scan.limitMessage};
        return false;
    }
    bool ok = scan.wellFormed;
    if (ok) {
        DecodeContext ctx{options, local, r, header.versionMinor > VAC_FORMAT_VERSION_MINOR, kHeaderSize, &scan.layers};
        ok = decodePayload(assembled, ctx);
    }
    if (!ok) {
        fault = Fault{Code::BadPayload, kHeaderSize, "",
                      "a chunk the range needs is not well-formed (read the file whole for where)"};
        return false;
    }
    r.document.versionMajor = header.versionMajor;
    r.document.versionMinor = header.versionMinor;
    for (Diagnostic d : local.items()) {
        d.location.offset = places.fileOffset(d.location.offset);
        diags.add(std::move(d));
    }
    for (SourceMap::LayerMap& lm : r.sourceMap.layers) {
        lm.offset = places.fileOffset(lm.offset);
        for (CellKind kind : kCellKinds)
            for (std::uint64_t& at : lm.cells[kind]) at = places.fileOffset(at);
    }
    return true;
}

// The decoded cells of layer li against their entries (spec 10.9.6): ids, own intervals, and
// the span of the chunks of each cell's boundary.
std::optional<Fault> BinaryRangeReader::Impl::checkCells(std::size_t li, const std::vector<bool>& selected,
                                                         const Layer& l) const {
    for (int k = 0; k < 6; ++k) {  // the decoder kept every cell the entries count, else no check can align
        std::uint64_t n = 0;
        for (std::size_t i = layers[li].first; i < layers[li].last; ++i)
            if (selected[i]) n += entries[i].cells[k];
        if (n != l.count(kCellKinds[k])) return std::nullopt;
    }
    std::vector<TimeSpan> own;
    std::vector<std::vector<std::size_t>> bounds;
    const bool spans = ownSpans(l, own, bounds);
    std::vector<std::size_t> entryOf;  // flat cell -> entry
    std::array<std::size_t, 6> at{};
    for (int k = 0; k < 6; ++k)
        for (std::size_t i = layers[li].first; i < layers[li].last; ++i) {
            if (!selected[i]) continue;
            const IndexEntry x = entries[i];
            for (std::uint64_t j = 0; j < x.cells[k]; ++j, ++at[k]) {
                const std::size_t c = entryOf.size();
                entryOf.push_back(i);
                const Id id = l.idOf(CellRef{kCellKinds[k], static_cast<std::uint32_t>(at[k])});
                if (id < x.minId || id > x.maxId)
                    return Fault{Code::IndexSpan, kHeaderSize + x.offset, entryPath(index, i),
                                 "cell " + std::to_string(id) + " is outside the entry's id range [" +
                                     std::to_string(x.minId) + ", " + std::to_string(x.maxId) + "]"};
                if (spans && (own[c].first < x.start || own[c].last > x.end))
                    return Fault{Code::IndexSpan, kHeaderSize + x.offset, entryPath(index, i),
                                 "cell " + std::to_string(id) + " lives in " + interval(own[c].first, own[c].last) +
                                     ", outside the entry's span " + interval(x.start, x.end)};
            }
        }
    if (!spans) return std::nullopt;
    // A cell's boundary is needed whenever the cell lives (spec 10.9.4).
    for (std::size_t c = 0; c < bounds.size() && c < entryOf.size(); ++c)
        for (std::size_t d : bounds[c]) {
            const IndexEntry x = entries[entryOf[d]];
            if (own[c].first < x.start || own[c].last > x.end)
                return Fault{Code::IndexSpan, kHeaderSize + x.offset, entryPath(index, entryOf[d]),
                             "the entry's span " + interval(x.start, x.end) + " misses " +
                                 interval(own[c].first, own[c].last) +
                                 ", where a cell whose boundary holds one of its cells lives"};
        }
    return std::nullopt;
}

// The document of the selected chunks: assembled into a smaller payload, decoded and checked;
// not `whole`, only their cells, unchecked and without a depth order (to see what they
// reference).
ReadResult BinaryRangeReader::Impl::decode(const std::vector<bool>& selected, bool whole, Diagnostics& diags) const {
    std::string assembled;
    Places places;
    for (const Piece& p : documentFields) copyPiece(payload, p, assembled, places);
    for (std::size_t li = 0; li < layers.size(); ++li)
        if (std::optional<Fault> f = assembleLayer(li, selected, whole, assembled, places)) return failed(diags, *f);
    ReadResult r;
    r.sourceMap.binary = true;
    std::optional<Fault> fault;
    if (!decodeAssembled(assembled, places, r, diags, fault)) return failed(diags, *fault);
    for (std::size_t li = 0; whole && li < layers.size() && li < r.document.layers.size(); ++li)
        if (std::optional<Fault> f = checkCells(li, selected, r.document.layers[li])) return failed(diags, *f);
    return r;
}

// Adds the ids of `part` (cells just decoded) to `have`, and selects, in `selected` and `next`,
// the chunks that may hold a cell they reference that is in none of `have` (spec 10.9.5: by id
// range, among the chunks that hold a kind the reference can name). True when it selected one.
bool BinaryRangeReader::Impl::selectReferenced(const Document& part, std::vector<std::unordered_set<Id>>& have,
                                               std::vector<bool>& selected, std::vector<bool>& next,
                                               std::vector<IdRanges>& byId) const {
    bool more = false;
    for (std::size_t li = 0; li < part.layers.size() && li < layers.size(); ++li) {
        const Layer& l = part.layers[li];
        for (CellKind kind : kCellKinds)
            for (std::uint32_t i = 0; i < l.count(kind); ++i) have[li].insert(l.idOf(CellRef{kind, i}));
        auto want = [&](Id id, CellKindSet kinds) {
            if (have[li].count(id)) return;
            if (byId.empty())
                for (const LayerParts& parts : layers) byId.emplace_back(entries, parts);
            byId[li].find(id, [&](std::size_t i) {
                bool holds = false;
                const IndexEntry x = entries[i];
                for (std::size_t k = 0; k < 6; ++k) holds = holds || ((kinds >> k & 1u) && x.cells[k]);
                if (holds && !selected[i]) selected[i] = next[i] = more = true;
            });
        };
        for (CellKind kind : kCellKinds)
            for (std::uint32_t i = 0; i < l.count(kind); ++i) forEachReference(l, CellRef{kind, i}, want);
    }
    return more;
}

// The chunks of the times, then those their cells reference, until none is missing: each
// batch decoded alone for its references, then all of them once, whole.
ReadResult BinaryRangeReader::Impl::range(double t0, double t1, Diagnostics& diags) const {
    if (!indexed) return readBinary(bytes, options, diags);
    if (const std::optional<Fault>& f = prepare()) return failed(diags, *f);
    std::vector<bool> selected(entries.size());
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const TimeSpan s = entries.span(i);
        selected[i] = s.first <= t1 && s.last >= t0;
    }
    std::vector<bool> batch = selected;
    std::vector<std::unordered_set<Id>> have(layers.size());
    std::vector<IdRanges> byId;  // made the first time a reference is missing
    for (bool more = true; more;) {
        if (std::find(selected.begin(), selected.end(), false) == selected.end()) break;  // all: nothing to add
        Diagnostics ignored;  // the whole decode below reports what matters
        const ReadResult part = decode(batch, false, ignored);
        if (!part.ok()) break;
        std::vector<bool> next(entries.size());
        more = selectReferenced(part.document, have, selected, next, byId);
        batch.swap(next);
    }
    return decode(selected, true, diags);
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
const std::vector<TimeChunkInfo>& BinaryRangeReader::chunks() const {
    std::call_once(impl_->infosMade, [this] {
        for (std::size_t i = 0; i < impl_->entries.size(); ++i) {
            const IndexEntry x = impl_->entries[i];
            impl_->infos.push_back(
                {static_cast<std::size_t>(x.layer), x.start, x.end, kHeaderSize + x.offset, x.length, x.total()});
        }
    });
    return impl_->infos;
}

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
