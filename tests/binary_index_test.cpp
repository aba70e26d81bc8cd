// SPDX-License-Identifier: MIT
// The time index and the range reader (spec 10.9): slices of a range equal slices of the
// whole, files without an index still read, and every kind of lying index is caught
// (INDEX_RANGE, INDEX_SPAN) before it could give a wrong slice.
#if VAC_HAVE_BINARY
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>

#include <gtest/gtest.h>

#include "binary/container.hpp"
#include "binary/crc.hpp"
#include "binary/time_index.hpp"
#include "binary/wire.hpp"
#include "test_util.hpp"
#include "vac/binary.hpp"
#include "vac/binary_index.hpp"
#include "vac/gen.hpp"
#include "vac/io.hpp"
#include "vac/query.hpp"

using namespace vac;

namespace {

Document longDocument() {
    GenOptions o;
    o.strokes = 120;
    o.faces = 12;
    o.keys = 3;
    o.samples = 12;
    o.events = 8;
    o.preset = GenPreset::Long;
    return generateDocument(o).document;
}

std::string indexed(const Document& doc, std::size_t chunkCells = 48) {
    WriteOptions o;
    o.timeIndex = true;
    o.indexChunkCells = chunkCells;
    std::string out;
    WriteResult w = writeBinary(doc, o, out);
    EXPECT_TRUE(w.ok()) << w.message();
    return out;
}

std::string sliceTextAt(const Document& doc, double t) { return vac::test::sliceTextOf(slice(doc, t).document, t); }

// The two forms of an index (spec 10.9.3): the entry table our writer emits, and the TimeChunk
// messages of earlier writers.
enum class Form { Table, Chunks };
const char* formName(Form f) { return f == Form::Table ? "table" : "chunks"; }

// The file with the payload bytes [begin, end) replaced (header lengths and CRC-32 fixed up).
std::string withPayloadBytes(const std::string& file, std::size_t begin, std::size_t end, const std::string& bytes) {
    std::string_view payload(file.data() + kBinaryHeaderSize, file.size() - kBinaryHeaderSize);
    std::string p = std::string(payload.substr(0, begin)) + bytes + std::string(payload.substr(end));
    binary::Header h = binary::decodeHeader(file.data());
    h.storedLength = h.payloadLength = p.size();
    h.crc = binary::crc32Of(p);
    std::string out(kBinaryHeaderSize, '\0');
    binary::encodeHeader(h, &out[0]);
    return out + p;
}

// The index field of a file (time_table or time_index): its bytes, with tag and length.
struct IndexField {
    std::size_t begin = 0, end = 0;
    std::vector<binary::IndexEntry> entries;
};
IndexField indexField(const std::string& file) {
    std::string_view payload(file.data() + kBinaryHeaderSize, file.size() - kBinaryHeaderSize);
    std::vector<binary::LayerExtent> layers;
    binary::IndexBytes index;
    EXPECT_TRUE(binary::topLevel(payload, layers, index));
    EXPECT_TRUE(index.present());
    const std::string_view v = index.bytes();
    IndexField f;
    f.begin = static_cast<std::size_t>(v.data() - payload.data()) - 1 - binary::varintBytes(v.size());
    f.end = static_cast<std::size_t>(v.data() - payload.data()) + v.size();
    std::string why;
    binary::Entries entries;
    EXPECT_TRUE(binary::openEntries(index, entries, why)) << why;
    for (std::size_t i = 0; i < entries.size(); ++i) f.entries.push_back(entries[i]);
    return f;
}

std::string encoded(const std::vector<binary::IndexEntry>& entries, Form form) {
    std::string coded;
    binary::Encoder e(coded, 0);
    (form == Form::Table ? binary::encodeTable : binary::encodeIndex)(e, entries);
    e.finish();
    return coded;
}

// The file with its index entries changed by `edit`, in `form`.
std::string withEntries(const std::string& file, const std::function<void(std::vector<binary::IndexEntry>&)>& edit,
                        Form form = Form::Table) {
    IndexField f = indexField(file);
    edit(f.entries);
    return withPayloadBytes(file, f.begin, f.end, encoded(f.entries, form));
}

// The file as an earlier writer wrote it: the same entries as TimeChunk messages.
std::string withChunks(const std::string& file) {
    return withEntries(
        file, [](auto&) {}, Form::Chunks);
}

// The file with the bytes of its entry table (the value of field 6) changed by `edit`.
std::string withTable(const std::string& file, const std::function<void(std::string&)>& edit) {
    IndexField f = indexField(file);
    const std::string table = encoded(f.entries, Form::Table);
    const auto* p = reinterpret_cast<const unsigned char*>(table.data()) + 1;  // past the tag
    std::uint64_t length = 0;
    EXPECT_TRUE(binary::wire::varint(p, p + 10, length));
    std::string value(reinterpret_cast<const char*>(p), static_cast<std::size_t>(length));
    edit(value);
    std::string coded;
    binary::Encoder e(coded, 0);
    e.bytesElement(binary::kTimeTableField, value);
    e.finish();
    return withPayloadBytes(file, f.begin, f.end, coded);
}

std::vector<double> times(const Document& doc) {
    std::vector<double> ts;
    for (double t : keyTimes(doc.layers[0])) {
        ts.push_back(t);
        ts.push_back(t + 0.5);
    }
    return ts;
}

}  // namespace

TEST(BinaryTimeIndex, FullReadGivesTheSameDocument) {
    const Document doc = longDocument();
    const std::string bytes = indexed(doc);
    Diagnostics d;
    ReadResult r = readBinary(bytes, ReadOptions{}, d);
    ASSERT_TRUE(r.ok()) << test::dump(d);
    EXPECT_FALSE(d.hasErrors()) << test::dump(d);
    EXPECT_FALSE(d.has(Code::UnknownField));
    EXPECT_TRUE(r.document == doc);
}

TEST(BinaryTimeIndex, SlicesOfARangeAreSlicesOfTheWhole) {
    const Document doc = longDocument();
    const std::string bytes = indexed(doc, 16);
    Diagnostics d;
    auto reader = BinaryRangeReader::fromBytes(bytes, ReadOptions{}, d);
    ASSERT_TRUE(reader) << test::dump(d);
    ASSERT_TRUE(reader->indexed());
    ASSERT_GT(reader->chunks().size(), 10u);
    EXPECT_TRUE(reader->checkIndex(d)) << test::dump(d);
    double decoded = 0;  // the fraction of the cells each slice decoded, summed
    for (double t : times(doc)) {
        SliceResult s;
        Diagnostics sd;
        ASSERT_TRUE(reader->sliceAt(t, s, sd)) << t << "\n" << test::dump(sd);
        EXPECT_EQ(vac::test::sliceTextOf(s.document, t), sliceTextAt(doc, t)) << "t = " << t;
        EXPECT_EQ(s.skipped.size(), slice(doc, t).skipped.size()) << t;
        ReadResult part = reader->readRange(t, t, sd);
        ASSERT_TRUE(part.ok());
        decoded += static_cast<double>(part.document.cellCount()) / static_cast<double>(doc.cellCount());
        Frame f, whole = frameAt(doc, t);
        ASSERT_TRUE(reader->frameAt(t, f, sd));
        EXPECT_EQ(f.drawables.size(), whole.drawables.size()) << t;
    }
    // 120 strokes in chunks of 16 cells: a slice decodes well under the whole.
    EXPECT_LT(decoded / static_cast<double>(times(doc).size()), 0.6)
        << "a slice should decode a part of a long animation";
}

// The depth order of a range is the whole one restricted to the decoded cells, in the same
// relative order: when order_index is explicit and jumps between chunks (reversed, shuffled),
// and when it is implied (as generated, and grouped by kind: long runs of one kind, which the
// reader takes 32 at a time).
TEST(BinaryTimeIndex, TheDepthOrderOfARangeIsTheWholeOneRestricted) {
    for (int shuffle = 0; shuffle < 4; ++shuffle) {
        Document doc = longDocument();
        std::vector<CellRef>& order = doc.layers[0].order;
        if (shuffle == 1) {
            std::mt19937 rng(7);
            std::shuffle(order.begin(), order.end(), rng);
        } else if (shuffle == 0) {
            std::reverse(order.begin(), order.end());
        } else if (shuffle == 3) {
            std::stable_sort(order.begin(), order.end(), [](CellRef a, CellRef b) { return a.kind < b.kind; });
        }
        const std::string bytes = indexed(doc, 16);
        Diagnostics d;
        auto reader = BinaryRangeReader::fromBytes(bytes, ReadOptions{}, d);
        ASSERT_TRUE(reader && reader->indexed()) << test::dump(d);
        const Layer& whole = doc.layers[0];
        for (double t : times(doc)) {
            Diagnostics rd;
            ReadResult part = reader->readRange(t, t, rd);
            ASSERT_TRUE(part.ok()) << test::dump(rd);
            const Layer& l = part.document.layers[0];
            ASSERT_LT(l.order.size(), whole.order.size()) << "t = " << t << ": the range should be a part";
            const IdIndex index(l);
            std::vector<CellRef> expected;
            for (CellRef r : whole.order)
                if (std::optional<CellRef> p = index.find(whole.idOf(r))) expected.push_back(*p);
            EXPECT_TRUE(expected == l.order) << "shuffle " << shuffle << ", t = " << t;
            EXPECT_EQ(vac::test::sliceTextOf(slice(part.document, t).document, t), sliceTextAt(doc, t)) << t;
        }
    }
}

TEST(BinaryTimeIndex, RangesValidateAndReadWithFileOffsets) {
    const Document doc = longDocument();
    const std::string bytes = indexed(doc);
    Diagnostics d;
    auto reader = BinaryRangeReader::fromBytes(bytes, ReadOptions{}, d);
    ASSERT_TRUE(reader);
    const std::vector<double> keys = keyTimes(doc.layers[0]);
    const double mid = keys[keys.size() / 2];
    Diagnostics vd;
    ValidateSummary v = reader->validateRange(mid - 1, mid + 1, ValidateOptions{}, vd);
    EXPECT_TRUE(v.valid()) << test::dump(vd);
    ReadResult r = reader->readRange(mid - 1, mid + 1, vd);
    ASSERT_TRUE(r.ok());
    for (const auto& lm : r.sourceMap.layers)
        for (CellKind k : kCellKinds)
            for (std::uint64_t at : lm.cells[k]) EXPECT_LT(at, bytes.size());
}

TEST(BinaryTimeIndex, FilesWithoutAnIndexStillRead) {
    const Document doc = longDocument();
    for (bool compress : {false, true}) {
        std::string bytes;
        WriteOptions o;
        o.compress = compress;
        ASSERT_TRUE(writeBinary(doc, o, bytes).ok());
        Diagnostics d;
        auto reader = BinaryRangeReader::fromBytes(bytes, ReadOptions{}, d);
        ASSERT_TRUE(reader) << test::dump(d);
        EXPECT_FALSE(reader->indexed());
        const double t = keyTimes(doc.layers[0])[1];
        SliceResult s;
        ASSERT_TRUE(reader->sliceAt(t, s, d));
        EXPECT_EQ(vac::test::sliceTextOf(s.document, t), sliceTextAt(doc, t));
    }
}

TEST(BinaryTimeIndex, CompressionAndAnIndexAreRefusedTogether) {
    WriteOptions o;
    o.timeIndex = true;
    o.compress = true;
    std::string out;
    WriteResult w = writeBinary(longDocument(), o, out);
    EXPECT_FALSE(w.ok());
    EXPECT_TRUE(out.empty());
}

// Entries that do not tile their layer, or name what is not there (spec 10.9.6, first item):
// TimeChunk entries are refused on opening, a table on the first read (opening reads none of
// its records); either way no slice, and the full reader reads the document and reports it.
TEST(BinaryTimeIndex, LyingRangesAreCaughtBeforeAnySlice) {
    const Document doc = longDocument();
    const std::string bytes = indexed(doc);
    const double t = keyTimes(doc.layers[0])[1];
    const std::vector<std::pair<std::string, std::function<void(std::vector<binary::IndexEntry>&)>>> lies = {
        {"beyond the payload", [](auto& e) { e.back().offset += 1u << 30; }},
        {"overlapping", [](auto& e) { e[3].offset -= 1, e[3].length += 1; }},
        {"a gap", [](auto& e) { e[3].length -= 1; }},
        {"no such layer", [](auto& e) { e[2].layer = 7; }},
        {"an entry left out", [](auto& e) { e.erase(e.begin() + 4); }},
        {"the last entry left out", [](auto& e) { e.pop_back(); }},
        {"the entries out of order", [](auto& e) { std::swap(e[2], e[3]); }},
        {"an empty span", [](auto& e) { std::swap(e[1].start, e[1].end), e[1].end -= 1; }},
        {"a span that is not finite", [](auto& e) { e[1].end = INFINITY; }},
        {"an id range upside down", [](auto& e) { std::swap(e[1].minId, e[1].maxId), e[1].minId += 1; }},
        {"five counts", [](auto& e) { e[1].cellCounts = 5; }},
    };
    for (Form form : {Form::Table, Form::Chunks})
        for (const auto& [name, edit] : lies) {
            if (form == Form::Table && name == "five counts") continue;  // a record has six
            const std::string lying = withEntries(bytes, edit, form);
            const std::string what = name + " (" + formName(form) + ")";
            Diagnostics d;
            auto reader = BinaryRangeReader::fromBytes(lying, ReadOptions{}, d);
            if (form == Form::Chunks) {
                EXPECT_FALSE(reader) << what;
            } else {
                ASSERT_TRUE(reader) << what << "\n" << test::dump(d);
                EXPECT_TRUE(reader->indexed());
                SliceResult s;
                EXPECT_FALSE(reader->sliceAt(t, s, d)) << what;
                EXPECT_FALSE(reader->readRange(t, t, d).ok()) << what;
            }
            EXPECT_TRUE(d.has(Code::IndexRange)) << what << "\n" << test::dump(d);
            // The full reader reads the document and reports the lie.
            Diagnostics full;
            ReadResult r = readBinary(lying, ReadOptions{}, full);
            EXPECT_TRUE(r.ok()) << what;
            EXPECT_TRUE(full.has(Code::IndexRange)) << what;
            EXPECT_TRUE(r.document == doc) << what;
        }
}

// A table whose size is not its header's, whose records are too short to hold their fields,
// or an index in both forms: refused on opening (INDEX_RANGE, spec 10.9.6, first item).
TEST(BinaryTimeIndex, ATableOfTheWrongSizeIsRefusedOnOpening) {
    const Document doc = longDocument();
    const std::string bytes = indexed(doc);
    auto set32 = [](std::string& t, std::size_t at, std::uint32_t v) {
        for (int i = 0; i < 4; ++i) t[at + i] = static_cast<char>(v >> (8 * i));
    };
    const std::vector<std::pair<std::string, std::function<void(std::string&)>>> lies = {
        {"one record more than its bytes",
         [&](std::string& t) { set32(t, 4, static_cast<std::uint32_t>((t.size() - 8) / 64 + 1)); }},
        {"a byte too many", [](std::string& t) { t.push_back('\0'); }},
        {"a cut record", [](std::string& t) { t.resize(t.size() - 1); }},
        {"records of 32 bytes",
         [&](std::string& t) {
             set32(t, 0, 32);
             set32(t, 4, static_cast<std::uint32_t>((t.size() - 8) / 32));
         }},
        {"no header", [](std::string& t) { t.resize(7); }},
        {"a count that overflows", [&](std::string& t) { set32(t, 0, 0xFFFFFFFFu), set32(t, 4, 0xFFFFFFFFu); }},
    };
    for (const auto& [name, edit] : lies) {
        const std::string lying = withTable(bytes, edit);
        Diagnostics d;
        EXPECT_FALSE(BinaryRangeReader::fromBytes(lying, ReadOptions{}, d)) << name;
        EXPECT_TRUE(d.has(Code::IndexRange)) << name << "\n" << test::dump(d);
        Diagnostics full;
        ReadResult r = readBinary(lying, ReadOptions{}, full);
        EXPECT_TRUE(r.ok() && r.document == doc) << name;
        EXPECT_TRUE(full.has(Code::IndexRange)) << name;
    }
    // Both forms of the index in one payload.
    const IndexField f = indexField(bytes);
    const std::string both =
        withPayloadBytes(bytes, f.begin, f.end, encoded(f.entries, Form::Chunks) + encoded(f.entries, Form::Table));
    Diagnostics d;
    EXPECT_FALSE(BinaryRangeReader::fromBytes(both, ReadOptions{}, d));
    EXPECT_TRUE(d.has(Code::IndexRange)) << test::dump(d);
    Diagnostics full;
    EXPECT_TRUE(readBinary(both, ReadOptions{}, full).ok());
    EXPECT_TRUE(full.has(Code::IndexRange)) << test::dump(full);
    // Longer records than this version's: their further bytes are skipped.
    const std::string wide = withTable(bytes, [&](std::string& t) {
        std::string out = t.substr(0, 8);
        for (std::size_t at = 8; at < t.size(); at += 64) out += t.substr(at, 64) + std::string(16, '\x7f');
        set32(out, 0, 80);
        t = out;
    });
    Diagnostics wd;
    auto reader = BinaryRangeReader::fromBytes(wide, ReadOptions{}, wd);
    ASSERT_TRUE(reader) << test::dump(wd);
    EXPECT_TRUE(reader->checkIndex(wd)) << test::dump(wd);
    const double t = keyTimes(doc.layers[0])[1] + 0.5;
    SliceResult s;
    ASSERT_TRUE(reader->sliceAt(t, s, wd)) << test::dump(wd);
    EXPECT_EQ(vac::test::sliceTextOf(s.document, t), sliceTextAt(doc, t));
}

// Opening a table reads none of its records: records of garbage still open, and the first
// read finds them wrong.
TEST(BinaryTimeIndex, OpeningReadsNoRecord) {
    const std::string bytes = indexed(longDocument());
    const std::string garbage = withTable(bytes, [](std::string& t) {
        for (std::size_t i = 8; i < t.size(); ++i) t[i] = '\xff';
    });
    Diagnostics d;
    auto reader = BinaryRangeReader::fromBytes(garbage, ReadOptions{}, d);
    ASSERT_TRUE(reader) << test::dump(d);
    EXPECT_FALSE(d.hasErrors());
    EXPECT_FALSE(reader->readRange(0, 1, d).ok());
    EXPECT_TRUE(d.has(Code::IndexRange)) << test::dump(d);
}

// Files of earlier writers (TimeChunk entries, field 5) still read by range and whole.
TEST(BinaryTimeIndex, TimeChunkEntriesStillReadByRange) {
    const Document doc = longDocument();
    const std::string bytes = withChunks(indexed(doc, 16));
    Diagnostics d;
    ReadResult whole = readBinary(bytes, ReadOptions{}, d);
    ASSERT_TRUE(whole.ok());
    EXPECT_FALSE(d.hasErrors()) << test::dump(d);
    EXPECT_FALSE(d.has(Code::UnknownField));
    EXPECT_TRUE(whole.document == doc);
    auto reader = BinaryRangeReader::fromBytes(bytes, ReadOptions{}, d);
    ASSERT_TRUE(reader && reader->indexed()) << test::dump(d);
    EXPECT_TRUE(reader->checkIndex(d)) << test::dump(d);
    for (double t : times(doc)) {
        SliceResult s;
        Diagnostics sd;
        ASSERT_TRUE(reader->sliceAt(t, s, sd)) << t << "\n" << test::dump(sd);
        EXPECT_EQ(vac::test::sliceTextOf(s.document, t), sliceTextAt(doc, t)) << "t = " << t;
    }
}

// A reader that does not know the table (field 6) skips it and reads the same document
// (spec 10.9.8): the document without the field is the document with it.
TEST(BinaryTimeIndex, WithoutTheTableTheDocumentIsTheSame) {
    const Document doc = longDocument();
    const std::string bytes = indexed(doc);
    const IndexField f = indexField(bytes);
    const std::string dropped = withPayloadBytes(bytes, f.begin, f.end, "");
    Diagnostics d;
    ReadResult r = readBinary(dropped, ReadOptions{}, d);
    ASSERT_TRUE(r.ok());
    EXPECT_FALSE(d.hasErrors()) << test::dump(d);
    EXPECT_TRUE(r.document == doc);
    auto reader = BinaryRangeReader::fromBytes(dropped, ReadOptions{}, d);
    ASSERT_TRUE(reader);
    EXPECT_FALSE(reader->indexed());
}

TEST(BinaryTimeIndex, LyingChunksNeverGiveASlice) {
    const Document doc = longDocument();
    const std::string bytes = indexed(doc);
    Diagnostics d0;
    auto honest = BinaryRangeReader::fromBytes(bytes, ReadOptions{}, d0);
    ASSERT_TRUE(honest);
    const std::size_t j = honest->chunks().size() / 2;
    const double elsewhere = honest->chunks().back().end + 100;  // a time no cell is near
    const std::vector<std::pair<std::string, std::function<void(std::vector<binary::IndexEntry>&)>>> lies = {
        {"counts", [&](auto& e) { e[j].cells[0] += 1, e[j + 1].cells[0] -= 1; }},
        {"ids",
         [&](auto& e) {
             e[j].maxId = e[j].minId;
             e[j].start = e[j].end = elsewhere;
         }},
        {"a span its key cells are not in", [&](auto& e) { e[j].start = e[j].end = elsewhere; }},
        {"bytes that are not whole fields",
         [&](auto& e) { e[j].length -= 1, e[j + 1].offset -= 1, e[j + 1].length += 1; }},
    };
    for (Form form : {Form::Table, Form::Chunks})
        for (const auto& [name, edit] : lies) {
            const std::string what = name + " (" + formName(form) + ")";
            const std::string lying = withEntries(bytes, edit, form);
            Diagnostics d;
            auto reader = BinaryRangeReader::fromBytes(lying, ReadOptions{}, d);
            ASSERT_TRUE(reader) << what << "\n" << test::dump(d);
            const double t =
                name == "counts" || name == "bytes that are not whole fields" ? honest->chunks()[j].start : elsewhere;
            SliceResult s;
            EXPECT_FALSE(reader->sliceAt(t, s, d)) << what;
            EXPECT_TRUE(d.has(Code::IndexSpan) || d.has(Code::IndexRange)) << what << "\n" << test::dump(d);
            Diagnostics c;
            EXPECT_FALSE(reader->checkIndex(c)) << what;
        }
    // A span too narrow for a chunk a slice does not decode: only the whole check sees it.
    for (Form form : {Form::Table, Form::Chunks}) {
        const std::string narrow = withEntries(
            bytes, [&](auto& e) { e[j].end = e[j].start; }, form);
        Diagnostics d;
        auto reader = BinaryRangeReader::fromBytes(narrow, ReadOptions{}, d);
        ASSERT_TRUE(reader);
        EXPECT_FALSE(reader->checkIndex(d));
        EXPECT_TRUE(d.has(Code::IndexSpan)) << test::dump(d);
    }
}

TEST(BinaryTimeIndex, OpeningReadsNoCell) {
    // Garbage where every cell is: opening still succeeds (it looks at the index only) and
    // a slice that needs a damaged chunk fails rather than guessing.
    const Document doc = longDocument();
    std::string bytes = indexed(doc);
    Diagnostics d;
    auto reader = BinaryRangeReader::fromBytes(bytes, ReadOptions{}, d);
    ASSERT_TRUE(reader);
    const TimeChunkInfo c = reader->chunks()[reader->chunks().size() / 2];
    std::string damaged = bytes;
    for (std::uint64_t i = 2; i + 2 < c.length; ++i) damaged[c.offset + i] = '\xff';
    Diagnostics dd;
    auto r2 = BinaryRangeReader::fromBytes(damaged, ReadOptions{}, dd);
    ASSERT_TRUE(r2) << test::dump(dd);
    SliceResult s;
    EXPECT_FALSE(r2->sliceAt((c.start + c.end) / 2, s, dd));
    EXPECT_TRUE(dd.hasErrors());
}

TEST(BinaryTimeIndex, OpensMappedFiles) {
    const Document doc = longDocument();
    const std::string path = std::string(VAC_BINARY_DIR) + "/binary_index_test.vacb";
    {
        std::string bytes = indexed(doc);
        std::FILE* f = std::fopen(path.c_str(), "wb");
        ASSERT_TRUE(f);
        std::fwrite(bytes.data(), 1, bytes.size(), f);
        std::fclose(f);
    }
    Diagnostics d;
    auto reader = BinaryRangeReader::open(path, ReadOptions{}, d);
    ASSERT_TRUE(reader) << test::dump(d);
    const double t = keyTimes(doc.layers[0])[2] + 0.25;
    SliceResult s;
    ASSERT_TRUE(reader->sliceAt(t, s, d));
    EXPECT_EQ(vac::test::sliceTextOf(s.document, t), sliceTextAt(doc, t));
    Diagnostics missing;
    EXPECT_FALSE(BinaryRangeReader::open(path + ".none", ReadOptions{}, missing));
    EXPECT_TRUE(missing.has(Code::IoError));
}
#endif  // VAC_HAVE_BINARY
