// SPDX-License-Identifier: MIT
#include "binary/time_index.hpp"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <cstring>

#include "binary/kinds.hpp"
#include "binary/view.hpp"
#include "binary/wire.hpp"
#include "vac/query.hpp"

namespace vac::binary {

namespace {

// "Every time" (spec 10.9.4): the widest finite span.
constexpr TimeSpan kEvery{-DBL_MAX, DBL_MAX};

void widen(TimeSpan& s, const TimeSpan& by) {
    s.first = std::min(s.first, by.first);
    s.last = std::max(s.last, by.last);
}

// Flat cell numbers: the cells of kind slot k are base[k] .. base[k] + count[k] - 1, and the
// slots are in an order where a valid layer's boundaries point only to earlier cells.
struct Flat {
    std::size_t base[6] = {}, count[6] = {};
    std::size_t size = 0;
    explicit Flat(const Layer& l) {
        for (int k = 0; k < 6; ++k) {
            base[k] = size;
            count[k] = l.count(kCellKinds[k]);
            size += count[k];
        }
    }
    std::size_t of(CellRef r) const { return base[kindSlot(r.kind)] + r.index; }
};

}  // namespace

// Boundaries in the order KV, KE, KF, IV, IE, IF point backwards (spec 3.3) in a valid layer.
bool ownSpans(const Layer& l, std::vector<TimeSpan>& own, std::vector<std::vector<std::size_t>>& bounds) {
    const Flat flat(l);
    const IdIndex index(l);
    own.assign(flat.size, TimeSpan{});
    bounds.assign(flat.size, {});
    for (int k = 0; k < 6; ++k)
        for (std::size_t i = 0; i < flat.count[k]; ++i) {
            const CellRef ref{kCellKinds[k], static_cast<std::uint32_t>(i)};
            const std::size_t c = flat.base[k] + i;
            const std::optional<TimeSpan> t = timeSpan(l, index, ref);
            if (!t || !std::isfinite(t->first) || !std::isfinite(t->last)) return false;
            own[c] = TimeSpan{std::min(t->first, t->last), std::max(t->first, t->last)};
            for (CellRef b : boundary(l, index, ref)) {
                const std::size_t d = flat.of(b);
                if (d >= c) return false;
                widen(own[c], own[d]);
                bounds[c].push_back(d);
            }
        }
    return true;
}

std::uint64_t IndexEntry::total() const {
    std::uint64_t n = 0;
    for (std::uint64_t c : cells) n += c;
    return n;
}

// need(c): own(c) and the needs of the cells whose boundary holds c, which come later.
bool needSpans(const Layer& l, std::vector<TimeSpan>& need) {
    std::vector<TimeSpan> own;
    std::vector<std::vector<std::size_t>> bounds;
    if (!ownSpans(l, own, bounds)) return false;
    need = own;
    for (std::size_t c = need.size(); c-- > 0;)
        for (std::size_t d : bounds[c]) widen(need[d], need[c]);
    return true;
}

namespace {

// The id of cell i of kind slot k (kCellKinds order).
Id cellId(const Layer& l, int k, std::size_t i) {
    return l.idOf(CellRef{kCellKinds[k], static_cast<std::uint32_t>(i)});
}

}  // namespace

namespace {

// Whether a chunk of n cells with entry e ends before a cell needed over s: at `target`
// cells; where the array turns back in time; and, once it has an eighth of that, where the
// cell would more than double its span or is far shorter-lived than its span (so that cells
// alive over the whole animation do not widen the chunks of short-lived ones).
bool cut(const IndexEntry& e, std::size_t n, const TimeSpan& s, std::size_t target) {
    if (n >= target || s.first < e.start) return true;
    if (n < std::max<std::size_t>(target / 8, 1)) return false;
    const double width = e.end - e.start;
    const double widened = std::max(e.end, s.last) - e.start;
    return widened > 2 * width + 1 || 8 * (s.last - s.first) + 1 < width;
}

}  // namespace

void planChunks(const Layer& l, std::size_t target, std::vector<CellRange>& ranges, std::vector<IndexEntry>& entries) {
    const Flat flat(l);
    std::vector<TimeSpan> need;
    const bool known = needSpans(l, need);
    target = std::max<std::size_t>(target, 1);
    // Each kind's array in runs of at most `target` cells; a new run also starts where a cell
    // is needed before the current run's span begins (the array turns back in time: a document
    // made of parts that are each in time order).
    for (int k = 0; k < 6; ++k)
        for (std::size_t i = 0; i < flat.count[k]; ++i) {
            const TimeSpan s = known ? need[flat.base[k] + i] : kEvery;
            const Id id = cellId(l, k, i);
            IndexEntry* e = entries.empty() ? nullptr : &entries.back();
            CellRange* r = ranges.empty() ? nullptr : &ranges.back();
            if (!e || r->to[k] != i || cut(*e, r->to[k] - r->from[k], s, target)) {
                CellRange fresh;
                fresh.from[k] = fresh.to[k] = i;
                ranges.push_back(fresh);
                IndexEntry x;
                x.cellCounts = 6;
                x.start = s.first, x.end = s.last, x.minId = x.maxId = id;
                entries.push_back(x);
                e = &entries.back();
                r = &ranges.back();
            }
            ++r->to[k];
            ++e->cells[k];
            e->start = std::min(e->start, s.first);
            e->end = std::max(e->end, s.last);
            e->minId = std::min<std::uint64_t>(e->minId, id);
            e->maxId = std::max<std::uint64_t>(e->maxId, id);
        }
}

namespace {

// Table 10.5: where each field of a record is.
enum RecordAt : std::size_t {
    kOffsetAt = 0,
    kLengthAt = 8,
    kLayerAt = 12,
    kStartAt = 16,
    kEndAt = 24,
    kMinIdAt = 32,
    kMaxIdAt = 36,
    kCellsAt = 40
};

}  // namespace

void encodeTable(Encoder& e, const std::vector<IndexEntry>& entries) {
    if (entries.empty()) return;
    std::string t(kTableHeaderSize + kTableRecordSize * entries.size(), '\0');
    wire::storeLittle(&t[0], kTableRecordSize, 4);
    wire::storeLittle(&t[4], entries.size(), 4);
    for (std::size_t i = 0; i < entries.size(); ++i) {
        const IndexEntry& x = entries[i];
        char* r = &t[kTableHeaderSize + kTableRecordSize * i];
        wire::storeLittle(r + kOffsetAt, x.offset, 8);
        wire::storeLittle(r + kLengthAt, x.length, 4);
        wire::storeLittle(r + kLayerAt, x.layer, 4);
        wire::storeLittle(r + kStartAt, wire::bitsOf(x.start), 8);
        wire::storeLittle(r + kEndAt, wire::bitsOf(x.end), 8);
        wire::storeLittle(r + kMinIdAt, x.minId, 4);
        wire::storeLittle(r + kMaxIdAt, x.maxId, 4);
        for (std::size_t k = 0; k < 6; ++k) wire::storeLittle(r + kCellsAt + 4 * k, x.cells[k], 4);
    }
    e.bytesField(kTimeTableField, t);
}

void encodeIndex(Encoder& e, const std::vector<IndexEntry>& entries) {
    if (entries.empty()) return;
    const std::size_t m = e.begin(kTimeIndexField);
    for (const IndexEntry& x : entries) {
        const std::size_t c = e.begin(1);
        e.varintField(1, x.layer);
        e.varintField(2, x.offset);
        e.varintField(3, x.length);
        if (!sameBits(x.start, 0.0)) e.doubleField(4, x.start);
        if (!sameBits(x.end, 0.0)) e.doubleField(5, x.end);
        e.packedVarints(6, x.cells, x.cells + std::min<std::size_t>(x.cellCounts, 6),
                        [](std::uint64_t v) { return v; });
        e.varintField(7, x.minId);
        e.varintField(8, x.maxId);
        e.end(c);
    }
    e.end(m);
}

namespace {

using Byte = unsigned char;

// One field of a TimeChunk (table 10.4) into x; fields of another wire type are skipped.
void entryField(IndexEntry& x, std::uint64_t field, unsigned type, const Byte* b, const Byte* e) {
    std::uint64_t v = 0;
    const Byte* q = b;
    if (type == wire::kVarint) wire::varint(q, e, v);
    auto count = [&](std::uint64_t c) {
        if (x.cellCounts < 6) x.cells[x.cellCounts] = c;
        ++x.cellCounts;
    };
    const bool varint = type == wire::kVarint, fixed = type == wire::kFixed64;
    switch (field) {
        case 1:
            if (varint) x.layer = static_cast<std::uint32_t>(v);
            break;
        case 2:
            if (varint) x.offset = v;
            break;
        case 3:
            if (varint) x.length = v;
            break;
        case 4:
            if (fixed) x.start = view::fixed64(b);
            break;
        case 5:
            if (fixed) x.end = view::fixed64(b);
            break;
        case 6:
            if (varint) count(v);
            if (type == wire::kLen)
                for (const Byte* p = b; p < e && wire::varint(p, e, v);) count(v);
            break;
        case 7:
            if (varint) x.minId = static_cast<std::uint32_t>(v);
            break;
        case 8:
            if (varint) x.maxId = static_cast<std::uint32_t>(v);
            break;
        default: break;
    }
}

}  // namespace

std::vector<IndexEntry> parseIndex(std::string_view bytes) {
    std::vector<IndexEntry> out;
    out.reserve(bytes.size() / 32);  // an entry takes about 40 bytes: one allocation, mostly
    WireError err;
    wire::fields(bytes, 0, "/time_index", err,
                 [&](std::uint64_t f, unsigned t, const Byte* b, const Byte* e, std::uint64_t) {
                     if (f != 1 || t != wire::kLen) return true;
                     IndexEntry x;
                     wire::fields(wire::view(b, e), 0, "", err,
                                  [&](std::uint64_t g, unsigned u, const Byte* cb, const Byte* ce, std::uint64_t) {
                                      entryField(x, g, u, cb, ce);
                                      return true;
                                  });
                     out.push_back(x);
                     return true;
                 });
    return out;
}

Entries Entries::ofTable(std::string_view table) {
    Entries x;
    x.table_ = reinterpret_cast<const Byte*>(table.data()) + kTableHeaderSize;
    x.stride_ = wire::loadLittle32(x.table_ - kTableHeaderSize);
    x.count_ = wire::loadLittle32(x.table_ - kTableHeaderSize + 4);
    return x;
}

IndexEntry Entries::record(std::size_t i) const {
    const Byte* r = table_ + stride_ * i;
    IndexEntry x;
    x.offset = wire::loadLittle64(r + kOffsetAt);
    x.length = wire::loadLittle32(r + kLengthAt);
    x.layer = wire::loadLittle32(r + kLayerAt);
    x.start = view::fixed64(r + kStartAt);
    x.end = view::fixed64(r + kEndAt);
    x.minId = wire::loadLittle32(r + kMinIdAt);
    x.maxId = wire::loadLittle32(r + kMaxIdAt);
    for (std::size_t k = 0; k < 6; ++k) x.cells[k] = wire::loadLittle32(r + kCellsAt + 4 * k);
    x.cellCounts = 6;
    return x;
}

TimeSpan Entries::span(std::size_t i) const {
    if (!table_) return TimeSpan{parsed_[i].start, parsed_[i].end};
    const Byte* r = table_ + stride_ * i;
    return TimeSpan{view::fixed64(r + kStartAt), view::fixed64(r + kEndAt)};
}

bool checkTable(std::string_view table, std::string& why) {
    const auto* p = reinterpret_cast<const Byte*>(table.data());
    if (table.size() < kTableHeaderSize) {
        why = "the entry table has " + std::to_string(table.size()) + " bytes, less than its header";
        return false;
    }
    const std::uint64_t stride = wire::loadLittle32(p), count = wire::loadLittle32(p + 4);
    if (stride < kTableRecordSize) {
        why = "the entry table's records have " + std::to_string(stride) + " bytes, fewer than the " +
              std::to_string(kTableRecordSize) + " of their fields";
        return false;
    }
    if (table.size() - kTableHeaderSize != stride * count) {  // both below 2^32: no overflow
        why = "the entry table has " + std::to_string(table.size()) + " bytes, where its header says " +
              std::to_string(count) + " records of " + std::to_string(stride);
        return false;
    }
    return true;
}

bool topLevel(std::string_view payload, std::vector<LayerExtent>& layers, IndexBytes& index) {
    WireError err;
    const auto* begin = reinterpret_cast<const Byte*>(payload.data());
    index = IndexBytes();
    // A repeated occurrence of the index would merge (10.4.5): the last one holds here, and the
    // entries of the others make it lie.
    return wire::fields(
        payload, 0, "", err, [&](std::uint64_t f, unsigned t, const Byte* b, const Byte* e, std::uint64_t) {
            if (t != wire::kLen) return true;
            if (f == 4)
                layers.push_back({static_cast<std::uint64_t>(b - begin), static_cast<std::uint64_t>(e - begin)});
            else if (f == kTimeIndexField) index.chunks = wire::view(b, e);
            else if (f == kTimeTableField) index.table = wire::view(b, e);
            return true;
        });
}

std::string entryPath(const IndexBytes& index, std::size_t i) {
    const std::string base = index.table.data() ? "/time_table" : "/time_index";
    if (i == entryNone) return base;
    return base + (index.table.data() ? "/records[" : "/chunks[") + std::to_string(i) + "]";
}

bool openEntries(const IndexBytes& index, Entries& entries, std::string& why) {
    if (index.chunks.data() && index.table.data()) {
        why = "the payload has both a time_index and a time_table: at most one index is allowed";
        return false;
    }
    if (!index.table.data()) {
        entries = Entries(parseIndex(index.chunks));
        return true;
    }
    if (!checkTable(index.table, why)) return false;
    entries = Entries::ofTable(index.table);
    return true;
}

namespace {

// The fields of [b, e) of a layer: none may be a cell or curve_deltas.
bool noCells(std::string_view payload, std::uint64_t b, std::uint64_t e) {
    WireError err;
    return wire::fields(payload.substr(b, e - b), 0, "", err,
                        [](std::uint64_t f, unsigned t, const Byte*, const Byte*, std::uint64_t) {
                            return f != 12 && !(t == wire::kLen && isCellField(f));
                        });
}

std::string span(const IndexEntry& x) {
    return "[" + std::to_string(x.offset) + ", " + std::to_string(x.offset + x.length) + ")";
}

}  // namespace

bool checkEntries(std::string_view payload, const std::vector<LayerExtent>& layers, const Entries& entries,
                  std::size_t& bad, std::string& why) {
    std::uint64_t at = 0;  // where the next entry of the current layer must start
    IndexEntry previous, x;
    for (std::size_t i = 0; i < entries.size(); ++i, previous = x) {
        x = entries[i];
        bad = i;
        if (x.layer >= layers.size()) {
            why = "names layer " + std::to_string(x.layer) + ", but the payload has " + std::to_string(layers.size());
            return false;
        }
        const LayerExtent& l = layers[x.layer];
        const bool firstOfLayer = i == 0 || previous.layer != x.layer;
        if (i > 0 && x.layer < previous.layer) {
            why = "comes after an entry of a later layer";
            return false;
        }
        if (x.offset < l.begin || x.length > l.end - l.begin || x.offset - l.begin > l.end - l.begin - x.length) {
            why = "has the bytes " + span(x) + ", outside its layer's message [" + std::to_string(l.begin) + ", " +
                  std::to_string(l.end) + ")";
            return false;
        }
        if (firstOfLayer) {
            for (std::uint64_t k = (i == 0 ? 0 : previous.layer + 1); k < x.layer; ++k)
                if (!noCells(payload, layers[k].begin, layers[k].end)) {
                    why = "leaves the cells of layer " + std::to_string(k) + " out of the index";
                    bad = i;
                    return false;
                }
            if (!noCells(payload, l.begin, x.offset)) {
                why = "does not start at the layer's first cell: cells or curve deltas come before " + span(x);
                return false;
            }
        } else if (x.offset != at) {
            why = std::string(x.offset < at ? "overlaps the previous entry" : "leaves a gap after the previous entry") +
                  " (it starts at " + std::to_string(x.offset) + ", the previous one ends at " + std::to_string(at) +
                  ")";
            return false;
        }
        at = x.offset + x.length;
        if (x.cellCounts != 6) {
            why = "has " + std::to_string(x.cellCounts) + " cell counts instead of 6";
            return false;
        }
        if (!(std::isfinite(x.start) && std::isfinite(x.end) && x.start <= x.end)) {
            why = "has the span [" + std::to_string(x.start) + ", " + std::to_string(x.end) +
                  "], not finite times in order";
            return false;
        }
        if (x.minId > x.maxId) {
            why = "has an id range whose minimum is above its maximum";
            return false;
        }
        const bool lastOfLayer = i + 1 == entries.size() || entries[i + 1].layer != x.layer;
        if (lastOfLayer && !noCells(payload, at, l.end)) {
            why = "is the layer's last, but cells or curve deltas follow it";
            return false;
        }
    }
    const std::uint64_t from = entries.size() == 0 ? 0 : entries[entries.size() - 1].layer + 1;
    for (std::uint64_t k = from; k < layers.size(); ++k)
        if (!noCells(payload, layers[k].begin, layers[k].end)) {
            bad = entries.size();
            why = "leaves the cells of layer " + std::to_string(k) + " out of the index";
            return false;
        }
    return true;
}

bool checkChunk(std::string_view chunk, const IndexEntry& entry, Code& code, std::string& why) {
    std::uint64_t counts[6] = {0, 0, 0, 0, 0, 0};
    int lastKind = -1;
    bool deltas = false, whole = true;
    WireError err;
    const bool walked =
        wire::fields(chunk, 0, "", err, [&](std::uint64_t f, unsigned t, const Byte*, const Byte*, std::uint64_t) {
            if (t == wire::kLen && isCellField(f) && !deltas) {
                const int k = static_cast<int>(f - kFirstCellField);
                if (k < lastKind) return whole = false;
                lastKind = k;
                ++counts[k];
                return true;
            }
            if (t == wire::kLen && f == 12 && !deltas) return deltas = true;
            return whole = false;
        });
    if (!walked || !whole) {
        why = "the chunk's bytes are not whole cell fields in kind order followed by at most one curve_deltas";
        code = Code::IndexRange;
        return false;
    }
    for (int k = 0; k < 6; ++k)
        if (counts[k] != entry.cells[k]) {
            why = std::string("the chunk holds ") + std::to_string(counts[k]) + " " + kCellField.slots[k] +
                  " where its entry says " + std::to_string(entry.cells[k]);
            code = Code::IndexSpan;
            return false;
        }
    return true;
}

bool checkSpans(const Document& doc, const Entries& entries, std::size_t& bad, std::string& why) {
    for (std::size_t li = 0; li < doc.layers.size(); ++li) {
        const Layer& l = doc.layers[li];
        std::vector<std::size_t> mine;
        for (std::size_t i = 0; i < entries.size(); ++i)
            if (entries[i].layer == li) mine.push_back(i);
        if (mine.empty()) continue;
        const Flat flat(l);
        for (int k = 0; k < 6; ++k) {
            std::uint64_t n = 0;
            for (std::size_t i : mine) n += entries[i].cells[k];
            if (n != flat.count[k]) {
                bad = mine.front();
                why = "the entries of layer " + std::to_string(li) + " count " + std::to_string(n) + " " +
                      kCellField.slots[k] + ", the layer has " + std::to_string(flat.count[k]);
                return false;
            }
        }
        std::vector<TimeSpan> need;
        const bool known = needSpans(l, need);
        for (int k = 0; k < 6; ++k) {
            std::size_t c = 0;
            for (std::size_t i : mine) {
                const IndexEntry x = entries[i];
                for (std::uint64_t j = 0; j < x.cells[k]; ++j, ++c) {
                    bad = i;
                    const Id id = cellId(l, k, c);
                    if (id < x.minId || id > x.maxId) {
                        why = std::string(kCellField.slots[k]) + "[" + std::to_string(c) + "] (id " +
                              std::to_string(id) + ") is outside the entry's id range [" + std::to_string(x.minId) +
                              ", " + std::to_string(x.maxId) + "]";
                        return false;
                    }
                    // Spans are only known when every cell's could be computed (needSpans).
                    if (!known || flat.base[k] + c >= need.size()) continue;
                    const TimeSpan& s = need[flat.base[k] + c];
                    if (s.first < x.start || s.last > x.end) {
                        why = std::string(kCellField.slots[k]) + "[" + std::to_string(c) + "] (id " +
                              std::to_string(id) + ") is needed in [" + std::to_string(s.first) + ", " +
                              std::to_string(s.last) + "], which the entry's span [" + std::to_string(x.start) + ", " +
                              std::to_string(x.end) + "] does not hold";
                        return false;
                    }
                }
            }
        }
    }
    return true;
}

}  // namespace vac::binary
