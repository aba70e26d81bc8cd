// SPDX-License-Identifier: MIT
// The binary encoding (spec 10): lossless and deterministic round trips, the container's
// checks, the payload's checks, and every invalid conformance file.
#if VAC_HAVE_BINARY
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <regex>

#include <gtest/gtest.h>
#include <zlib.h>

#include <google/protobuf/util/message_differencer.h>

#include "binary/crc.hpp"
#include "binary/decimal.hpp"
#include "binary_oracle.hpp"
#include "test_util.hpp"
#include "vac.pb.h"
#include "vac/binary.hpp"
#include "vac/builder.hpp"
#include "vac/gen.hpp"
#include "vac/io.hpp"
#include "vac/xml.hpp"

using namespace vac;

namespace {

std::string encode(const Document& doc, bool compress = false, int level = -1) {
    std::string out, error;
    EXPECT_TRUE(writeBinary(doc, WriteOptions{Format::Binary, compress, level}, out).ok());
    return out;
}

struct Read {
    ReadResult result;
    Diagnostics diags;
};
Read decode(std::string_view bytes, const ReadOptions& options = {}) {
    Read r;
    r.result = readBinary(bytes, options, r.diags);
    return r;
}

// Binary -> model must give back the very same model, and writing it again the same bytes.
void expectRoundTrip(const Document& doc, const std::string& name) {
    for (bool compress : {false, true}) {
        std::string bytes = encode(doc, compress);
        Read r = decode(bytes);
        ASSERT_TRUE(r.result.ok()) << name << "\n" << test::dump(r.diags);
        EXPECT_FALSE(r.diags.hasErrors()) << name << "\n" << test::dump(r.diags);
        EXPECT_TRUE(r.result.document == doc)
            << name << (compress ? " (zlib)" : "") << ": the document read back differs";
        EXPECT_EQ(encode(r.result.document, compress), bytes) << name << ": writing again changed the bytes";
    }
}

std::string payloadOf(const std::string& container) { return container.substr(kBinaryHeaderSize); }

// A container around a hand-made payload (uncompressed, correct lengths and CRC-32).
std::string wrap(const std::string& payload, std::uint16_t minor = 0) {
    std::string out(kBinaryHeaderSize, '\0');
    std::memcpy(&out[0], "\x89VAC\r\n\x1a\n", 8);
    auto put = [&](std::size_t at, std::uint64_t v, int n) {
        for (int i = 0; i < n; ++i) out[at + i] = static_cast<char>((v >> (8 * i)) & 0xFF);
    };
    put(8, 1, 2);
    put(10, minor, 2);
    put(20, crc32(0, reinterpret_cast<const Bytef*>(payload.data()), static_cast<uInt>(payload.size())), 4);
    put(24, payload.size(), 8);
    put(32, payload.size(), 8);
    return out + payload;
}
std::string wrap(const pb::Document& m, std::uint16_t minor = 0) { return wrap(m.SerializeAsString(), minor); }

// One layer with one key edge whose curve is given as pb sequences.
pb::Document oneEdge() {
    pb::Document m;
    pb::Layer* l = m.add_layers();
    pb::KeyEdge* e = l->add_key_edges();
    e->set_id(1);
    e->set_closed(true);
    e->set_samples(1);  // x, y and width: one delta each, in the layer's curve_deltas
    for (int i = 0; i < 3; ++i) l->add_curve_deltas(2);
    l->add_order(pb::KEY_EDGE);
    return m;
}

Document sampleDocument() {
    auto p = test::parseXml(test::readText(test::sourcePath("conformance/valid/inbetween-cells.vac")));
    EXPECT_TRUE(p.result.ok());
    return p.result.document;
}

}  // namespace

// --- round trips (spec 10.5: the mapping to XML is total and lossless) --------------------

TEST(BinaryRoundTrip, EveryValidConformanceFileThroughBinaryAndBack) {
    auto files = test::filesIn("conformance/valid", ".vac");
    ASSERT_FALSE(files.empty());
    for (const std::string& f : files) {
        auto p = test::parseXml(test::readText(f));
        ASSERT_TRUE(p.result.ok()) << f;
        const std::string xml = vac::test::xmlOf(p.result.document);
        for (bool compress : {false, true}) {
            std::string bytes = encode(p.result.document, compress);
            Read r = decode(bytes);
            ASSERT_TRUE(r.result.ok()) << f << "\n" << test::dump(r.diags);
            EXPECT_TRUE(r.result.document == p.result.document) << f;
            // XML -> binary -> XML: identical canonical XML bytes.
            EXPECT_EQ(vac::test::xmlOf(r.result.document), xml) << f << (compress ? " (zlib)" : "");
            // binary -> XML -> binary: identical binary bytes.
            auto back = test::parseXml(vac::test::xmlOf(r.result.document));
            ASSERT_TRUE(back.result.ok()) << f;
            EXPECT_EQ(encode(back.result.document, compress), bytes) << f << (compress ? " (zlib)" : "");
            // The source map gives every cell a byte offset inside the container.
            ASSERT_EQ(r.result.sourceMap.layers.size(), r.result.document.layers.size()) << f;
            for (std::size_t li = 0; li < r.result.document.layers.size(); ++li)
                for (CellRef ref : r.result.document.layers[li].order) {
                    Location loc = r.result.sourceMap.locate(static_cast<int>(li), ref);
                    EXPECT_TRUE(loc.offset != kNoOffset &&
                                loc.offset < kBinaryHeaderSize + (compress ? 1u << 20 : bytes.size()))
                        << f;
                }
        }
    }
}

TEST(BinaryRoundTrip, EveryDoubleBitForBit) {
    std::mt19937_64 rng(777);
    Document doc;
    doc.layers.emplace_back();
    LayerBuilder b(doc.layers[0]);
    auto randomDouble = [&] {
        for (;;) {
            std::uint64_t bits = rng();
            double v;
            std::memcpy(&v, &bits, sizeof v);
            if (std::isfinite(v)) return v;
        }
    };
    std::vector<Sample> raw, decimal, edge;
    for (int i = 0; i < 500; ++i) raw.push_back({randomDouble(), randomDouble(), randomDouble()});
    for (int i = 0; i < 500; ++i)
        decimal.push_back({(static_cast<double>(rng() % 2000000) - 1000000.0) / 1000.0,
                           static_cast<double>(rng() % 100000) / 100.0, static_cast<double>(rng() % 7)});
    edge = {{-0.0, std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max()},
            {0.1 + 0.2, 1e-310, -std::numeric_limits<double>::min()},
            {9007199254740991.0, -9007199254740991.0, 1e22},
            {0.1, 123456789.123456789, 1e-22}};
    b.keyClosedEdge(randomDouble(), raw);
    b.keyClosedEdge(0.5, decimal);
    b.keyClosedEdge(-0.0, edge);
    std::vector<Sample> smooth;  // constant speed: second differences are zero
    for (int i = 0; i < 100; ++i) smooth.push_back({static_cast<double>(1000 + 1234 * i) / 1000.0, 5.5, 2});
    b.keyClosedEdge(1, smooth);
    b.keyVertex(-0.0, {1.0 / 3.0, 2.0 / 3.0}, Color{1.0 / 3.0, 255, 0, 0.1});
    b.keyVertex(1e300, {-0.0, 5e-324}, Color{0, 0, 0, 0});
    expectRoundTrip(doc, "random doubles");
    // Short decimals are coded as scaled integers: the decimal curve is far smaller than raw.
    std::string bytes = encode(doc);
    pb::Document m;
    ASSERT_TRUE(m.ParseFromString(payloadOf(bytes)));
    const pb::KeyEdge& d = m.layers(0).key_edges(1);
    EXPECT_EQ(d.curve_x().scale(), 3u);
    EXPECT_EQ(d.curve_x().raw_size(), 0);
    EXPECT_EQ(d.curve_y().scale(), 2u);
    EXPECT_EQ(d.curve_width().scale(), 0u);
    // Everything but the raw curve (the other curves, their deltas, the vertices) is less
    // than half of it.
    const std::size_t rawEdge = m.layers(0).key_edges(0).ByteSizeLong();
    EXPECT_LT((m.layers(0).ByteSizeLong() - rawEdge) * 2, rawEdge);
    EXPECT_GT(m.layers(0).key_edges(2).curve_x().raw_size(), 0);  // -0.0 has no decimal form
    // The steady line: second differences x0, the step, then zeros; y and width constant.
    // Leaving every zero out would break samples <= 4 (kept + 1): x keeps 22 (spec 10.4.2).
    const pb::KeyEdge& line = m.layers(0).key_edges(3);
    EXPECT_EQ(line.samples(), 100u);
    EXPECT_EQ(line.curve_x().order(), 1u);
    EXPECT_EQ(line.curve_x().kept(), 22u);
    EXPECT_EQ(line.curve_y().kept(), 1u);
    EXPECT_EQ(line.curve_width().kept(), 1u);
    EXPECT_EQ(d.curve_x().order(), 0u);  // random values: first differences are shorter
}

TEST(BinaryRoundTrip, StringsExtrasSettingsAndOrder) {
    Document doc;
    doc.versionMinor = 0;
    doc.meta.push_back({"title", "Tabs\tnewlines\nquotes\" <&> and unicode \xC3\xA9\xE2\x82\xAC"});
    doc.playback = Playback{0, 47, 12, PlayMode::Bounce, true, {}};
    doc.canvas = Canvas{300, 100, 300.5, 200, {}};
    doc.extras.attributes.push_back({"ext:owner", "me & you"});
    doc.extras.elements.push_back("<ext:tool name=\"x\"><ext:v>1</ext:v></ext:tool>");
    doc.layers.emplace_back();
    Layer& l = doc.layers[0];
    l.name = "  spaced  name  ";
    l.visible = false;
    Background bg;
    bg.color = Color{255, 255, 255, 1};
    bg.image = "frames/f*.png";
    bg.cover = false;
    bg.size = {640, 480};
    bg.repeat = BackgroundRepeat::RepeatY;
    bg.opacity = 0.5;
    bg.hold = false;
    bg.extras.attributes.push_back({"ext:a", "1"});
    l.background = bg;
    LayerBuilder b(l);
    Id v = b.keyVertex(0, {0, 0});
    Id w = b.keyVertex(0, {10, 0});
    Id e = b.keyOpenEdge(0, v, w, {{0, 0, 1}, {10, 0, 1}});
    l.keyVertices[0].extras.attributes.push_back({"ext:weight", "3"});
    l.keyVertices[0].extras.elements.push_back("<ext:note a=\"1\">text &amp; more</ext:note>");
    Id f =
        b.keyFace(0, {steinerCycle(v), halfedgeCycle({forward(e), backward(e)}, -0.0)}, Color{}, WindingRule::Negative);
    Id v2 = b.keyVertex(2, {0, 5});
    Id w2 = b.keyVertex(2, {10, 5});
    Id e2 = b.keyOpenEdge(2, v2, w2, {{0, 5, 1}, {10, 5, 1}});
    Id f2 = b.keyFace(2, {halfedgeCycle({forward(e2)}, 0.25)});
    Id iv = b.inbetweenVertex(v, v2);
    Id iw = b.inbetweenVertex(w, w2);
    b.inbetweenOpenEdge(halfedgePath({forward(e)}), halfedgePath({forward(e2)}), {{iv}}, {{iw}}, Color{1, 2, 3, 0.5});
    b.inbetweenClosedEdge(halfedgeCycle({forward(e)}, 0.5), steinerCycle(v2));
    AnimatedCycle ac;
    ac.nodes.push_back({0, e, Orientation::Forward, 1, 1, kNullLabel, 7});
    ac.nodes.push_back({1, iv, Orientation::None, 0, 0, 3, kNullLabel});
    b.inbetweenFace({f}, {f2}, {ac}, Color{9, 9, 9, 1}, WindingRule::NonZero);
    expectRoundTrip(doc, "strings and extras");
    // A depth order that is not the arrays' order is kept exactly (explicit indices).
    std::swap(l.order[0], l.order[1]);
    std::swap(l.order[2], l.order[5]);
    expectRoundTrip(doc, "permuted depth order");
    doc.layers.emplace_back();
    doc.versionMinor = 0;
    expectRoundTrip(doc, "two layers");
}

TEST(BinaryRoundTrip, OutputIsCanonicalProtobuf) {
    // Our payload is exactly what libprotobuf itself writes for the same message.
    std::string bytes = encode(sampleDocument());
    pb::Document m;
    ASSERT_TRUE(m.ParseFromString(payloadOf(bytes)));
    EXPECT_EQ(m.SerializeAsString(), payloadOf(bytes));
}

// The direct encoder against libprotobuf (spec 10.5.6): the same model as a message tree
// (binary_oracle.cpp) serialises to exactly our bytes, and libprotobuf's parse of our bytes
// is that message.
static void expectSameAsLibprotobuf(const Document& doc, const std::string& name) {
    pb::Document reference;
    std::string error;
    ASSERT_TRUE(binary::toMessage(doc, reference, error)) << name << ": " << error;
    const std::string ours = payloadOf(encode(doc));
    EXPECT_EQ(reference.SerializeAsString(), ours) << name;
    pb::Document parsed;
    ASSERT_TRUE(parsed.ParseFromString(ours)) << name;
    EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(parsed, reference)) << name;
}

TEST(BinaryDirectEncoder, EqualsLibprotobufOnEveryValidFile) {
    auto files = test::filesIn("conformance/valid", ".vac");
    ASSERT_FALSE(files.empty());
    for (const std::string& f : files) {
        auto p = test::parseXml(test::readText(f));
        ASSERT_TRUE(p.result.ok()) << f;
        expectSameAsLibprotobuf(p.result.document, f);
    }
}

TEST(BinaryDirectEncoder, EqualsLibprotobufOnGeneratedAndEdgeDocuments) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        GenOptions o;
        o.seed = seed;
        o.strokes = 40;
        o.samples = 200;  // long curves: messages and lengths of several bytes
        expectSameAsLibprotobuf(generateDocument(o).document, "generated " + std::to_string(seed));
    }
    // Oneof members at 0 next to non-zero defaults, raw values, a raw opacity (field 16,
    // after the extras), curves raw and decimal, explicit depth indices, empty strings.
    Document doc;
    doc.meta.push_back({"", "v"});
    doc.playback = Playback{0, -0.0, 0.5, PlayMode::Loop, true, {}};
    doc.canvas = Canvas{1.0 / 3, 0, 1e300, 2, {}};
    doc.layers.emplace_back();
    Layer& l = doc.layers[0];
    Background bg;
    bg.opacity = 1.0 / 3;
    bg.size = {0, 720.5};
    // Kept content must be writable XML (spec 7.11): an empty value, the smallest element.
    bg.extras.elements.push_back("<x:e/>");
    bg.extras.attributes.push_back({"x:a", ""});
    l.background = bg;
    LayerBuilder b(l);
    Id v = b.keyVertex(1.0 / 7, {-0.0, 3});
    Id w = b.keyVertex(0, {1e-300, 0});
    std::vector<Sample> curve;
    for (int i = 0; i < 300; ++i) curve.push_back({i * 0.125, i % 7 == 0 ? 1.0 / 3 : i * 0.5, 2});
    Id e = b.keyOpenEdge(0, v, w, curve, Color{1.0 / 3, 0, 0, 1});
    b.keyFace(0, {halfedgeCycle({forward(e), backward(e)}, 1.0 / 9)}, Color{}, WindingRule::Positive);
    std::swap(l.order[0], l.order[2]);
    expectSameAsLibprotobuf(doc, "edge values");
    doc.layers.emplace_back();  // l no longer refers to the first layer
    doc.layers[1].name = "second";
    expectSameAsLibprotobuf(doc, "two layers");
    doc.layers[0].background->opacity = 0;  // opacity_dec 0: written, its default is 1
    doc.layers[0].background->size = {1280, 0};
    expectSameAsLibprotobuf(doc, "zero oneof members");
}

// The writer's bytes are pinned (spec 10.5.6 and the writer's own choices of scale, order
// and left-out zeros, which libprotobuf does not make): the binary copies of the valid
// conformance files are what the writer makes of their XML, and a document of many value
// shapes hashes to the same bytes in every writer mode, as written when this test was added.
TEST(BinaryWriterBytes, ConformanceBinaryCopiesAreTheWritersOutput) {
    std::size_t compared = 0;
    for (const std::string& f : test::filesIn("conformance/binary/valid", ".vacb")) {
        const std::string name = f.substr(f.rfind('/') + 1);
        const std::string xml = test::sourcePath("conformance/valid/" + name.substr(0, name.size() - 1));
        auto p = test::parseXml(test::readText(xml));
        ASSERT_TRUE(p.result.ok()) << xml;
        EXPECT_EQ(encode(p.result.document), test::readText(f)) << name;
        ++compared;
    }
    EXPECT_GE(compared, 10u);
}

static std::uint64_t fnv1a(const std::string& s) {
    std::uint64_t h = 14695981039346656037ull;
    for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
    return h;
}

// Curves of every kind the scale search meets: short decimals with fewer decimals now and
// then (exceptions), constant runs (left-out zeros), smooth ramps (higher orders), raw values.
static Document pinnedDocument() {
    std::mt19937_64 rng(20261217);
    Document doc;
    doc.playback = Playback{0, 48, 24, PlayMode::Loop, false, {}};
    doc.layers.emplace_back();
    LayerBuilder b(doc, 0);
    for (int i = 0; i < 400; ++i) {
        const int n = 1 + static_cast<int>(rng() % 90), shape = i % 6;
        const double scale = std::pow(10.0, static_cast<double>(rng() % 7));
        std::vector<Sample> c;
        long x = static_cast<long>(rng() % 100000), dx = 0;
        for (int j = 0; j < n; ++j) {
            dx += static_cast<long>(rng() % 21) - 10;
            x += shape == 2 ? 7 : dx;
            double w = shape == 1 ? 2.5 : static_cast<double>(rng() % 400) / 100.0;
            double y = static_cast<double>(x) / scale;
            if (shape == 3 && rng() % 5 == 0) y = static_cast<double>(rng() % 100) / 10.0;
            if (shape == 4 && rng() % 17 == 0) y = 1.0 / 3.0;
            if (shape == 5) w = static_cast<double>(j) * 0.25;
            c.push_back({static_cast<double>(x) / 1000.0, y, w});
        }
        const double t = static_cast<double>(i % 48);
        Id a = b.keyVertex(t, {c.front().x, c.front().y});
        Id z = b.keyVertex(t, {c.back().x, c.back().y});
        b.keyOpenEdge(t, a, z, c, Color{static_cast<double>(rng() % 256) / 255.0, 0.5, 0.25, 1});
    }
    return doc;
}

// The one-pass path of encodeSequence and the search over every scale choose the same
// coding (spec 10.4.2, libvac's writer) on sequences made to reach each branch of either:
// mixed decimals, trailing zeros, exceptions, values near 2^51 and 2^53, -0, 1/3, huge and
// tiny magnitudes, constant runs and ramps.
TEST(BinaryWriterBytes, OnePassSequenceCodingEqualsTheSearch) {
    std::mt19937_64 rng(20261218);
    auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
    std::size_t fast = 0, compared = 0;
    for (int round = 0; round < 20000; ++round) {
        const std::size_t n = 1 + pick(round % 7 == 0 ? 400 : 40);
        const int decimals = static_cast<int>(pick(8)), kind = static_cast<int>(pick(10));
        const double p = std::pow(10.0, decimals);
        std::vector<double> v(n);
        long x = static_cast<long>(rng() % 2000000) - 1000000, dx = 0;
        for (std::size_t i = 0; i < n; ++i) {
            dx += static_cast<long>(pick(21)) - 10;
            x += kind == 1 ? 5 : dx;
            double value = static_cast<double>(kind == 2 ? x * 10 : x) / p;            // 2: trailing zeros
            if (kind == 3 && pick(6) == 0) value = static_cast<double>(x) / (p * 10);  // an exception
            if (kind == 4 && pick(3) == 0) value = static_cast<double>(x / 100) / p;   // fewer decimals
            if (kind == 5 && pick(20) == 0) value = pick(2) ? -0.0 : 1.0 / 3.0;        // no code
            if (kind == 6) value = static_cast<double>((std::int64_t{1} << (49 + pick(5))) - pick(1000)) / p;
            if (kind == 7) value = static_cast<double>(x) * 1e-15;
            if (kind == 8) value = static_cast<double>(x) * 1e12;
            if (kind == 9 && i > n / 2) value = v[i - 1];  // a constant tail
            v[i] = value;
        }
        const std::size_t stride = 1 + pick(3);  // as in a curve's samples
        std::vector<double> strided(n * stride, 7.0);
        for (std::size_t i = 0; i < n; ++i) strided[i * stride] = v[i];
        binary::SequenceCode a, b;
        std::vector<std::int64_t> sa, sb;
        const bool da = binary::encodeSequence(strided.data(), n, stride, a, sa);
        const bool db = binary::encodeSequenceBySearch(strided.data(), n, stride, b, sb);
        ASSERT_EQ(da, db) << "round " << round;
        if (!da) continue;
        ++compared;
        fast += a.exceptionIndex.empty() && b.exceptionIndex.empty();
        ASSERT_EQ(a.scale, b.scale) << "round " << round;
        ASSERT_EQ(a.order, b.order) << "round " << round;
        ASSERT_EQ(a.zeros, b.zeros) << "round " << round;
        ASSERT_EQ(a.count, n);
        ASSERT_EQ(b.count, n);
        ASSERT_TRUE(std::equal(a.ns.begin(), a.ns.begin() + static_cast<std::ptrdiff_t>(n), b.ns.begin()))
            << "round " << round;
        ASSERT_EQ(a.exceptionIndex, b.exceptionIndex) << "round " << round;
        ASSERT_EQ(a.exceptionValue, b.exceptionValue) << "round " << round;
    }
    EXPECT_GT(compared, 12000u);
    EXPECT_GT(fast, 8000u);
}

// The cells of a layer encoded by several threads (WriteOptions::threads) give the bytes of
// one thread, on every valid conformance file, on generated documents of several layers, on
// the pinned document, compressed or not, and for thread counts up to more than the cells.
TEST(BinaryWriterBytes, EveryThreadCountWritesTheSameBytes) {
    std::vector<std::pair<std::string, Document>> docs;
    for (const std::string& f : test::filesIn("conformance/valid", ".vac")) {
        auto p = test::parseXml(test::readText(f));
        ASSERT_TRUE(p.result.ok()) << f;
        docs.emplace_back(f, std::move(p.result.document));
    }
    GenOptions g;
    g.strokes = 300;
    Document two = generateDocument(g).document;
    g.seed = 2;
    two.layers.push_back(generateDocument(g).document.layers[0]);
    docs.emplace_back("two generated layers", std::move(two));
    docs.emplace_back("pinned", pinnedDocument());
    ASSERT_GT(docs.size(), 10u);
    std::size_t multi = 0;
    for (const auto& [name, doc] : docs)
        for (bool compress : {false, true}) {
            WriteOptions o{Format::Binary, compress, 1};
            o.threads = 1;
            std::string one;
            ASSERT_TRUE(writeBinary(doc, o, one).ok()) << name;
            for (unsigned threads : {2u, 3u, 7u, 1000u}) {
                o.threads = threads;
                std::string many;
                ASSERT_TRUE(writeBinary(doc, o, many).ok()) << name;
                EXPECT_TRUE(many == one) << name << ", " << threads << " threads";
                multi += doc.cellCount() > threads;
            }
        }
    EXPECT_GT(multi, 20u);
}

// The binary writer leaves curve samples to its encoder (spec 7.11: it meets each one as it
// codes it) but reports a curve value that is not finite as every writer does: the same
// diagnostics as the XML writer, with the other problems of the document, in the same order,
// with one thread or several.
TEST(BinaryWriterBytes, CurveValuesThatAreNotFiniteAreReportedAsByTheXmlWriter) {
    for (int shape = 0; shape < 4; ++shape) {
        Document doc;
        doc.layers.emplace_back();
        LayerBuilder b(doc, 0);
        Id first = 0;
        for (int i = 0; i < 40; ++i) {
            std::vector<Sample> c;
            for (int j = 0; j < 30; ++j) c.push_back({j * 0.5, i * 0.25, 1.5});
            if (i == 7) c[3].width = INFINITY;
            if (i == 31 && shape >= 1) c[29].x = NAN;
            Id a = b.keyVertex(0, {0, 0}), z = b.keyVertex(0, {1, 1});
            if (!first) first = a;
            b.keyOpenEdge(0, a, z, c);
        }
        if (shape >= 2) doc.layers[0].keyVertices[5].position.y = NAN;  // a problem before the curves
        if (shape == 3) doc.layers[0].keyEdges[7].curve[3].width = 2;   // only the NaN x is left
        std::string xml, bin = "kept";
        const WriteResult wx = writeXml(doc, xml);
        ASSERT_FALSE(wx.ok());
        for (unsigned threads : {1u, 2u, 5u}) {
            WriteOptions o{Format::Binary, false, -1};
            o.threads = threads;
            const WriteResult wb = writeBinary(doc, o, bin);
            EXPECT_TRUE(bin.empty());
            ASSERT_EQ(wb.diagnostics.size(), wx.diagnostics.size()) << shape << " " << wb.message();
            for (std::size_t k = 0; k < wx.diagnostics.size(); ++k) {
                EXPECT_EQ(wb.diagnostics[k].code, wx.diagnostics[k].code);
                EXPECT_EQ(wb.diagnostics[k].message, wx.diagnostics[k].message);
                EXPECT_EQ(wb.diagnostics[k].cells, wx.diagnostics[k].cells);
            }
        }
        EXPECT_NE(wx.message().find("curve sample"), std::string::npos) << wx.message();
    }
}

// A scalar's code looked for at a guessed scale first is the code of the search from scale
// 0 (spec 10.4.1: the smallest exact scale), whatever the guess.
TEST(BinaryWriterBytes, GuessedScalarScaleGivesTheSmallestScale) {
    std::mt19937_64 rng(7);
    std::size_t coded = 0;
    for (int round = 0; round < 200000; ++round) {
        const int decimals = static_cast<int>(rng() % 24);
        double v =
            static_cast<double>(static_cast<std::int64_t>(rng() % 20000001) - 10000000) / std::pow(10.0, decimals);
        if (round % 11 == 0)
            v = static_cast<double>((std::int64_t{1} << (45 + rng() % 9)) - static_cast<std::int64_t>(rng() % 99)) /
                std::pow(10.0, static_cast<double>(rng() % 5));
        if (round % 13 == 0) v = 1.0 / static_cast<double>(1 + rng() % 9);
        std::uint64_t plain = 0, guessed = 0;
        unsigned guess = static_cast<unsigned>(rng() % 26);
        const bool a = binary::encodeScalar(v, plain), b = binary::encodeScalar(v, guessed, guess);
        ASSERT_EQ(a, b) << v;
        if (a) ASSERT_EQ(plain, guessed) << v << " guess " << guess;
        coded += a;
    }
    EXPECT_GT(coded, 150000u);
}

TEST(BinaryWriterBytes, EveryModeWritesThePinnedBytes) {
    const Document doc = pinnedDocument();
    auto write = [&](bool compress, int level, bool index) {
        WriteOptions o{Format::Binary, compress, level};
        o.timeIndex = index;
        o.indexChunkCells = 64;
        std::string out;
        EXPECT_TRUE(writeBinary(doc, o, out).ok());
        return out;
    };
    const std::string plain = write(false, -1, false);
    EXPECT_EQ(fnv1a(plain), 0xbddfdb98b288a9d7ull);
    EXPECT_EQ(fnv1a(write(false, -1, true)), 0xe4e298a58a289c1eull);  // with an entry table (spec 10.9.3)
    // Compressed: one zlib stream of the same payload, as compress2 makes it at that level
    // (so the pin holds with any zlib build).
    const std::string payload = payloadOf(plain);
    for (int level : {1, 6}) {
        std::string z(compressBound(static_cast<uLong>(payload.size())), '\0');
        uLongf n = static_cast<uLongf>(z.size());
        ASSERT_EQ(compress2(reinterpret_cast<Bytef*>(&z[0]), &n, reinterpret_cast<const Bytef*>(payload.data()),
                            static_cast<uLong>(payload.size()), level),
                  Z_OK);
        z.resize(n);
        EXPECT_EQ(payloadOf(write(true, level, false)), z) << "level " << level;
    }
}

TEST(BinaryRoundTrip, ThroughTheIoEntryPoint) {
    Document doc = sampleDocument();
    for (bool compress : {false, true}) {
        std::string bytes, error;
        ASSERT_TRUE(encodeDocument(doc, WriteOptions{Format::Binary, compress, 1}, bytes).ok());
        Diagnostics d;
        Format f = Format::Unknown;
        ReadResult r = readDocument(std::vector<char>(bytes.begin(), bytes.end()), ReadOptions{}, d, &f);
        EXPECT_EQ(f, Format::Binary);
        ASSERT_TRUE(r.ok()) << test::dump(d);
        EXPECT_TRUE(r.document == doc);
    }
}

TEST(BinaryRoundTrip, ZlibLevelsAllReadBack) {
    Document doc = sampleDocument();
    std::string plain = encode(doc);
    for (int level = 0; level <= 9; ++level) {
        std::string z = encode(doc, true, level);
        Read r = decode(z);
        ASSERT_TRUE(r.result.ok()) << level << test::dump(r.diags);
        EXPECT_TRUE(r.result.document == doc) << level;
    }
    std::string out, error;
    EXPECT_FALSE(writeBinary(doc, WriteOptions{Format::Binary, true, 10}, out).ok());
}

// --- container (spec 10.2, 10.3) ----------------------------------------------------------

// The folded CRC-32 (crc.cpp) is zlib's on every length and alignment around its block
// sizes, and on a large buffer.
TEST(BinaryContainer, FastCrcIsZlibsCrc) {
    std::mt19937_64 rng(3309);
    std::string data(1 << 20, '\0');
    for (char& c : data) c = static_cast<char>(rng());
    for (std::size_t offset = 0; offset < 17; ++offset)
        for (std::size_t n = 0; n < 300; ++n) {
            const std::string_view s(data.data() + offset, n);
            ASSERT_EQ(binary::crc32Of(s), binary::crc32Zlib(s)) << offset << " " << n;
        }
    EXPECT_EQ(binary::crc32Of(data), binary::crc32Zlib(data));
    EXPECT_EQ(binary::crc32Of("123456789"), 0xCBF43926u);  // the standard check value
    EXPECT_EQ(binary::crc32Of(std::string(1000, 'a')), binary::crc32Zlib(std::string(1000, 'a')));
}

TEST(BinaryContainer, HeaderFieldsAreLittleEndianAtFixedOffsets) {
    std::string bytes = encode(sampleDocument());
    ASSERT_GE(bytes.size(), kBinaryHeaderSize);
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89VAC\r\n\x1a\n", 8));
    auto get = [&](std::size_t at, int n) {
        std::uint64_t v = 0;
        for (int i = n - 1; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
        return v;
    };
    EXPECT_EQ(get(8, 2), 1u);
    EXPECT_EQ(get(10, 2), 0u);
    EXPECT_EQ(get(12, 4), 0u);
    EXPECT_EQ(get(16, 4), 0u);
    std::string payload = payloadOf(bytes);
    EXPECT_EQ(get(20, 4), crc32(0, reinterpret_cast<const Bytef*>(payload.data()), static_cast<uInt>(payload.size())));
    EXPECT_EQ(get(24, 8), payload.size());
    EXPECT_EQ(get(32, 8), payload.size());
    std::string z = encode(sampleDocument(), true);
    bytes = z;
    EXPECT_EQ(get(16, 4), 1u);
    EXPECT_EQ(get(32, 8), payload.size());
    EXPECT_EQ(get(24, 8), z.size() - kBinaryHeaderSize);
}

TEST(BinaryContainer, EveryTruncationAndEveryByteFlipIsReportedNeverACrash) {
    Document doc = sampleDocument();
    for (bool compress : {false, true}) {
        std::string bytes = encode(doc, compress);
        for (std::size_t n = 0; n < bytes.size(); ++n) {
            Read r = decode(std::string_view(bytes.data(), n));
            EXPECT_FALSE(r.result.ok()) << n;
            EXPECT_TRUE(r.diags.hasFatal()) << n;
        }
        for (std::size_t i = 0; i < bytes.size(); ++i) {
            std::string bad = bytes;
            bad[i] = static_cast<char>(bad[i] ^ 0x20);
            Read r = decode(bad);
            // Every flip is caught by the signature, the header checks or the CRC-32, except
            // in the minor version: that is a legal file of a newer minor version.
            if (i == 10 || i == 11) EXPECT_TRUE(test::hasCode(r.diags, Code::NewerMinorVersion)) << i;
            else EXPECT_TRUE(r.diags.hasErrors()) << "byte " << i << (compress ? " (zlib)" : "");
        }
    }
}

TEST(BinaryContainer, RandomPayloadsWithValidFramingNeverCrash) {
    std::mt19937_64 rng(99);
    std::string base = payloadOf(encode(sampleDocument()));
    for (int round = 0; round < 3000; ++round) {
        std::string p = base;
        int edits = 1 + static_cast<int>(rng() % 4);
        for (int k = 0; k < edits; ++k) p[rng() % p.size()] = static_cast<char>(rng());
        if (round % 3 == 0) p.resize(rng() % p.size());
        Read r = decode(wrap(p));
        if (!r.result.ok()) {
            EXPECT_TRUE(r.diags.hasFatal());
            EXPECT_TRUE(r.diags.items().front().location.offset != kNoOffset);
        }
    }
}

TEST(BinaryContainer, DamagedSignatures) {
    std::string bytes = encode(sampleDocument());
    std::string lf = bytes;
    lf.erase(4, 1);  // CR LF -> LF
    Read r = decode(lf);
    EXPECT_TRUE(test::hasCode(r.diags, Code::BadMagic)) << test::dump(r.diags);
    r = decode("not a vac file at all");
    EXPECT_TRUE(test::hasCode(r.diags, Code::BadMagic));
    r = decode(bytes.substr(0, 3));
    EXPECT_TRUE(test::hasCode(r.diags, Code::Truncated));
    r = decode(std::string_view());
    EXPECT_TRUE(test::hasCode(r.diags, Code::Truncated));
    // The io entry point sends a damaged signature to the binary reader too.
    Diagnostics d;
    ReadResult rr = readDocument(std::vector<char>(lf.begin(), lf.end()), ReadOptions{}, d);
    EXPECT_TRUE(test::hasCode(d, Code::BadMagic)) << test::dump(d);
}

TEST(BinaryContainer, DecompressionLimits) {
    Document doc = sampleDocument();
    std::string z = encode(doc, true, 9);
    ReadOptions tight;
    tight.limits.maxBytes = z.size();  // the file fits, its payload does not
    Read r = decode(z, tight);
    EXPECT_TRUE(test::hasCode(r.diags, Code::LimitDecompressed)) << test::dump(r.diags);
    tight.limits.maxBytes = z.size() - 1;  // the input as given counts too (chapter 8)
    r = decode(z, tight);
    EXPECT_TRUE(test::hasCode(r.diags, Code::LimitBytes)) << test::dump(r.diags);
    ReadOptions ratio;
    ratio.limits.maxCompressionRatio = 1;
    r = decode(z, ratio);
    EXPECT_TRUE(test::hasCode(r.diags, Code::LimitDecompressed)) << test::dump(r.diags);
}

TEST(BinaryContainer, NewerMinorVersionIsReadWithAWarningAndUnknownFieldsAreIgnored) {
    pb::Document m = oneEdge();
    // Field 100 of a KeyEdge: unknown to this version.
    std::string payload = m.SerializeAsString();
    pb::Document withUnknown = oneEdge();
    withUnknown.mutable_layers(0)
        ->mutable_key_edges(0)
        ->GetReflection()
        ->MutableUnknownFields(withUnknown.mutable_layers(0)->mutable_key_edges(0))
        ->AddVarint(100, 5);
    Read r = decode(wrap(withUnknown));
    ASSERT_TRUE(r.result.ok()) << test::dump(r.diags);
    ASSERT_TRUE(test::hasCode(r.diags, Code::UnknownField));
    EXPECT_EQ(r.diags.items().front().severity, Severity::Warning);
    EXPECT_EQ(r.diags.items().front().location.path, "/layers[0]/key_edges[0]");
    EXPECT_EQ(r.diags.items().front().location.offset, kBinaryHeaderSize + 2);
    r = decode(wrap(withUnknown, 7));
    ASSERT_TRUE(r.result.ok());
    EXPECT_TRUE(test::hasCode(r.diags, Code::NewerMinorVersion));
    EXPECT_EQ(r.result.document.versionMinor, 7u);
    for (const Diagnostic& d : r.diags.items())
        if (d.code == Code::UnknownField) EXPECT_EQ(d.severity, Severity::Info);
}

// --- payload checks (spec 10.5): the same problems as the XML reader --------------------------

TEST(BinaryPayload, SemanticChecksMatchTheXmlReader) {
    struct Case {
        const char* name;
        void (*edit)(pb::Document&);
        Code code;
        const char* path;
    };
    const Case cases[] = {
        {"raw NaN time", [](pb::Document& m) { m.mutable_layers(0)->mutable_key_edges(0)->set_time_raw(NAN); },
         Code::NonFiniteNumber, "/layers[0]/key_edges[0]/time"},
        {"infinite curve",
         [](pb::Document& m) {
             pb::Numbers* x = m.mutable_layers(0)->mutable_key_edges(0)->mutable_curve_x();
             x->add_raw(INFINITY);
             m.mutable_layers(0)->mutable_curve_deltas()->RemoveLast();
         },
         Code::NonFiniteNumber, "/layers[0]/key_edges[0]/curve_x"},
        {"colour out of range",
         [](pb::Document& m) {
             auto* e = m.mutable_layers(0)->mutable_key_edges(0);
             for (double v : {256.0, 0.0, 0.0, 1.0}) e->add_color_raw(v);
         },
         Code::ColorOutOfRange, "/layers[0]/key_edges[0]/color"},
        {"alpha out of range",
         [](pb::Document& m) {
             auto* e = m.mutable_layers(0)->mutable_key_edges(0);
             for (std::uint64_t v : {0u, 0u, 0u, 4u << 5}) e->add_color(v);  // alpha 2: zigzag(2) = 4
         },
         Code::ColorOutOfRange, "/layers[0]/key_edges[0]/color"},
        {"three colour channels",
         [](pb::Document& m) {
             auto* e = m.mutable_layers(0)->mutable_key_edges(0);
             for (double v : {1.0, 2.0, 3.0}) e->add_color_raw(v);
         },
         Code::BadField, "/layers[0]/key_edges[0]/color"},
        {"id too large", [](pb::Document& m) { m.mutable_layers(0)->mutable_key_edges(0)->set_id(3000000000u); },
         Code::BadId, "/layers[0]/key_edges[0]/id"},
        {"decimal beyond 2^53",
         [](pb::Document& m) { m.mutable_layers(0)->set_curve_deltas(0, std::int64_t{1} << 53); }, Code::BadField,
         "/layers[0]/key_edges[0]/curve_x"},
        {"both raw and deltas",
         [](pb::Document& m) {
             m.mutable_layers(0)->mutable_key_edges(0)->mutable_curve_x()->add_raw(1.0);
             m.mutable_layers(0)->mutable_key_edges(0)->mutable_curve_x()->set_scale(1);
         },
         Code::BadField, "/layers[0]/key_edges[0]/curve_x"},
        {"exception index beyond the values",
         [](pb::Document& m) {
             auto* x = m.mutable_layers(0)->mutable_key_edges(0)->mutable_curve_x();
             x->add_exception_index(1);
             x->add_exception_value(5 << 5);
         },
         Code::BadField, "/layers[0]/key_edges[0]/curve_x"},
        {"exception without its value",
         [](pb::Document& m) { m.mutable_layers(0)->mutable_key_edges(0)->mutable_curve_x()->add_exception_index(0); },
         Code::BadField, "/layers[0]/key_edges[0]/curve_x"},
        {"order above 2",
         [](pb::Document& m) { m.mutable_layers(0)->mutable_key_edges(0)->mutable_curve_y()->set_order(3); },
         Code::BadField, "/layers[0]/key_edges[0]/curve_y"},
        {"deltas left over", [](pb::Document& m) { m.mutable_layers(0)->add_curve_deltas(1); }, Code::BadField,
         "/layers[0]/curve_deltas"},
        {"deltas missing", [](pb::Document& m) { m.mutable_layers(0)->mutable_key_edges(0)->set_samples(2); },
         Code::BadField, "/layers[0]/key_edges[0]/curve_x"},
        {"unknown winding",
         [](pb::Document& m) {
             auto* f = m.mutable_layers(0)->add_key_faces();
             f->set_id(9);
             f->set_winding(static_cast<pb::Winding>(9));
             m.mutable_layers(0)->add_order(pb::KEY_FACE);
         },
         Code::BadField, "/layers[0]/key_faces[0]/winding"},
        {"unknown cell kind in the order",
         [](pb::Document& m) { m.mutable_layers(0)->add_order(static_cast<pb::CellKind>(3)); }, Code::BadField,
         "/layers[0]/order"},
        {"bad UTF-8 layer name", [](pb::Document& m) { m.mutable_layers(0)->set_name("\xC3("); }, Code::BadString,
         "/layers[0]/name"},
        {"fps zero", [](pb::Document& m) { m.mutable_playback()->set_fps_dec(0); }, Code::BadValue, "/playback/fps"},
        {"unknown attribute kept",
         [](pb::Document& m) {
             auto* a = m.mutable_layers(0)->mutable_key_edges(0)->mutable_extras()->add_attributes();
             a->set_name("weight");
             a->set_value("1");
         },
         Code::UnknownAttribute, "/layers[0]/key_edges[0]/extras/attributes[0]"},
        {"kept attribute repeating a known one",
         [](pb::Document& m) {
             auto* a = m.mutable_layers(0)->mutable_key_edges(0)->mutable_extras()->add_attributes();
             a->set_name("curve");
             a->set_value("1");
         },
         Code::BadField, "/layers[0]/key_edges[0]/extras/attributes[0]"},
        {"kept element not XML",
         [](pb::Document& m) { m.mutable_layers(0)->mutable_extras()->add_elements("</layer><layer>"); },
         Code::BadField, "/layers[0]/extras/elements[0]"},
        {"node label too large",
         [](pb::Document& m) {
             auto* f = m.mutable_layers(0)->add_inbetween_faces();
             f->set_id(5);
             pb::AnimatedCycle* c = f->add_cycles();
             // label 3000000000 (the first gap), forward; cell 1; links 0 and none
             for (std::uint64_t v : {std::uint64_t{3000000000u} * 3 + 1, std::uint64_t{1}, std::uint64_t{1},
                                     std::uint64_t{1}, std::uint64_t{0}, std::uint64_t{0}})
                 c->add_nodes(v);
             m.mutable_layers(0)->add_order(pb::INBETWEEN_FACE);
         },
         Code::BadId, "/layers[0]/inbetween_faces[0]/cycles[0]/nodes"},
        {"animated cycle not 6 numbers per node",
         [](pb::Document& m) {
             auto* f = m.mutable_layers(0)->add_inbetween_faces();
             f->set_id(5);
             for (std::uint64_t v : {1u, 1u, 1u, 1u, 1u}) f->add_cycles()->add_nodes(v);
             m.mutable_layers(0)->add_order(pb::INBETWEEN_FACE);
         },
         Code::BadField, "/layers[0]/inbetween_faces[0]/cycles[0]/nodes"},
    };
    for (const Case& c : cases) {
        pb::Document m = oneEdge();
        c.edit(m);
        Read r = decode(wrap(m));
        EXPECT_TRUE(r.result.ok()) << c.name << "\n" << test::dump(r.diags);
        bool found = false;
        for (const Diagnostic& d : r.diags.items())
            if (d.code == c.code && d.location.path == c.path) found = true;
        EXPECT_TRUE(found) << c.name << ": expected " << codeInfo(c.code).name << " at " << c.path << "\n"
                           << test::dump(r.diags);
    }
}

TEST(BinaryPayload, UnknownXmlContentIsReportedAlikeInBothEncodings) {
    const std::string xml =
        "<?xml version=\"1.0\"?>\n<vac version=\"1.0\">\n  <layer>\n"
        "    <key-vertex id=\"1\" time=\"0\" position=\"0 0\" weight=\"2\" ext:ok=\"1\"><note/></key-vertex>\n"
        "  </layer>\n</vac>\n";
    auto p = test::parseXml(xml);
    ASSERT_TRUE(p.result.ok());
    Read r = decode(encode(p.result.document));
    ASSERT_TRUE(r.result.ok());
    EXPECT_EQ(test::codeNames(r.diags), test::codeNames(p.diags)) << test::dump(r.diags) << "--\n"
                                                                  << test::dump(p.diags);
    EXPECT_TRUE(r.result.document == p.result.document);
    ReadOptions drop;
    drop.keepExtras = false;
    r = decode(encode(p.result.document), drop);
    EXPECT_TRUE(r.result.document.layers[0].keyVertices[0].extras.empty());
}

TEST(BinaryPayload, CountsAreCheckedAgainstTheLimits) {
    pb::Document m = oneEdge();
    for (int i = 0; i < 4; ++i) m.add_layers();
    ReadOptions o;
    o.limits.maxLayers = 3;
    Read r = decode(wrap(m), o);
    EXPECT_FALSE(r.result.ok());
    EXPECT_TRUE(test::hasCode(r.diags, Code::LimitLayers));
    o = {};
    o.limits.maxCells = 0;
    r = decode(wrap(oneEdge()), o);
    EXPECT_TRUE(test::hasCode(r.diags, Code::LimitCells));
    o = {};
    o.limits.maxSamplesPerCurve = 0;
    r = decode(wrap(oneEdge()), o);
    EXPECT_TRUE(test::hasCode(r.diags, Code::LimitSamples));
    o = {};
    o.limits.maxStringBytes = 3;
    pb::Document named = oneEdge();
    named.mutable_layers(0)->set_name("long name");
    r = decode(wrap(named), o);
    EXPECT_TRUE(test::hasCode(r.diags, Code::LimitString));
}

// --- conformance/binary (spec 10): every invalid file gives its code -------------------------

TEST(BinaryConformance, EveryInvalidFileGivesItsCodeAndExitStatus) {
    std::string manifest = test::readText(test::sourcePath("conformance/binary/manifest.json"));
    std::regex entry("\\{\"file\": \"([^\"]+)\", \"code\": \"([A-Z_]+)\", \"exit\": ([0-9])");
    std::size_t count = 0;
    for (auto it = std::sregex_iterator(manifest.begin(), manifest.end(), entry); it != std::sregex_iterator(); ++it) {
        ++count;
        const std::string file = test::sourcePath("conformance/binary/" + (*it)[1].str());
        const std::string code = (*it)[2].str();
        const int exitStatus = std::stoi((*it)[3].str());
        EXPECT_NE(file.find("/" + code + "/"), std::string::npos) << file << ": directory and manifest disagree";
        std::string bytes = test::readText(file);
        ASSERT_FALSE(bytes.empty()) << file;
        Diagnostics d;
        static_cast<void>(
            readDocument(std::vector<char>(bytes.begin(), bytes.end()), ReadOptions{}, d));  // its diagnostics
        EXPECT_EQ(test::codeNames(d).empty() ? "" : test::codeNames(d).front(), code) << file << "\n" << test::dump(d);
        std::string out;
        EXPECT_EQ(test::run(test::tool("vac-validate") + " '" + file + "'", &out), exitStatus) << file << "\n" << out;
        EXPECT_NE(out.find(code), std::string::npos) << out;
    }
    EXPECT_EQ(count, test::filesIn("conformance/binary/invalid", ".vacb").size()) << "every file is in the manifest";
    EXPECT_GE(count, 20u);
}

// --- the wire format (spec 10.4.5): the direct decoder reads what libprotobuf reads ------------

namespace {

// A hand-written wire encoder, to make payloads libprotobuf would not write.
struct Wire {
    std::string out;
    Wire& varint(std::uint64_t v) {
        for (; v >= 0x80; v >>= 7) out += static_cast<char>((v & 0x7F) | 0x80);
        out += static_cast<char>(v);
        return *this;
    }
    Wire& tag(std::uint32_t field, unsigned type) { return varint((std::uint64_t{field} << 3) | type); }
    Wire& uint(std::uint32_t field, std::uint64_t v) { return tag(field, 0).varint(v); }
    Wire& fixed64(std::uint32_t field, double d) {
        tag(field, 1);
        std::uint64_t bits;
        std::memcpy(&bits, &d, 8);
        for (int i = 0; i < 8; ++i) out += static_cast<char>((bits >> (8 * i)) & 0xFF);
        return *this;
    }
    Wire& fixed32(std::uint32_t field, std::uint32_t v) {
        tag(field, 5);
        for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xFF);
        return *this;
    }
    Wire& bytes(std::uint32_t field, const std::string& b) {
        tag(field, 2).varint(b.size());
        out += b;
        return *this;
    }
    Wire& group(std::uint32_t field, const std::string& inner) {
        tag(field, 3);
        out += inner;
        return tag(field, 4);
    }
};
std::string packed(std::initializer_list<std::uint64_t> values) {
    Wire w;
    for (std::uint64_t v : values) w.varint(v);
    return w.out;
}
std::uint64_t zigzag(std::int64_t v) {
    return (static_cast<std::uint64_t>(v) << 1) ^ static_cast<std::uint64_t>(v >> 63);
}
std::string layerWith(const std::string& cells) { return Wire().bytes(4, cells).out; }

bool libprotobufParses(const std::string& payload) {
    pb::Document m;
    return m.ParseFromString(payload);
}

// What a reader reports, without offsets (they move when libprotobuf re-serialises).
std::string reportOf(const Diagnostics& d) {
    std::string s;
    for (const Diagnostic& x : d.items())
        s += std::string(codeInfo(x.code).name) + " " + x.location.path + ": " + x.message + "\n";
    return s;
}

// The direct decoder against libprotobuf: the payload is malformed for one exactly when it
// is for the other, and when it is not, reading it gives the same document and the same
// diagnostics as reading what libprotobuf makes of it (merged, packed, last values kept).
void expectLikeLibprotobuf(const std::string& payload, const std::string& what) {
    Read r = decode(wrap(payload));
    for (const Diagnostic& d : r.diags.items())
        if (codeInfo(d.code).severity == Severity::Fatal && d.code != Code::BadPayload) return;  // a limit
    const bool parses = libprotobufParses(payload);
    ASSERT_EQ(!test::hasCode(r.diags, Code::BadPayload), parses) << what << "\n" << test::dump(r.diags);
    if (!parses) {
        EXPECT_EQ(r.diags.items().size(), 1u) << what << ": BAD_PAYLOAD and nothing else\n" << test::dump(r.diags);
        return;
    }
    pb::Document m;
    ASSERT_TRUE(m.ParseFromString(payload));
    Read n = decode(wrap(m.SerializeAsString()));
    EXPECT_TRUE(r.result.document == n.result.document) << what;
    EXPECT_EQ(reportOf(r.diags), reportOf(n.diags)) << what;
}

std::vector<std::string> validPayloads() {
    std::vector<std::string> out;
    for (const std::string& f : test::filesIn("conformance/valid", ".vac")) {
        auto p = test::parseXml(test::readText(f));
        if (p.result.ok()) out.push_back(payloadOf(encode(p.result.document)));
    }
    return out;
}

}  // namespace

TEST(BinaryWire, EveryTruncationOfEveryValidPayloadIsCleanAndAgreesWithLibprotobuf) {
    for (const std::string& payload : validPayloads())
        for (std::size_t n = 0; n <= payload.size(); ++n)
            expectLikeLibprotobuf(payload.substr(0, n), "truncated at " + std::to_string(n));
}

TEST(BinaryWire, MutatedPayloadsAgreeWithLibprotobuf) {
    std::mt19937_64 rng(5);
    const std::vector<std::string> payloads = validPayloads();
    ASSERT_FALSE(payloads.empty());
    for (int round = 0; round < 20000; ++round) {
        std::string p = payloads[rng() % payloads.size()];
        if (p.empty()) continue;
        const int edits = 1 + static_cast<int>(rng() % 3);
        for (int k = 0; k < edits; ++k) {
            const std::size_t at = rng() % p.size();
            switch (rng() % 4) {
                case 0: p[at] = static_cast<char>(rng()); break;
                case 1: p[at] = static_cast<char>(p[at] ^ (1 << (rng() % 8))); break;
                case 2: p.insert(at, 1, static_cast<char>(rng())); break;
                default: p.erase(at, 1 + rng() % 3); break;
            }
            if (p.empty()) break;
        }
        expectLikeLibprotobuf(p, "round " + std::to_string(round));
    }
}

TEST(BinaryWire, UnpackedAndSplitRepeatedFieldsReadLikePacked) {
    // A key edge of 3 samples whose deltas (x: 10 5 -3, y: 7 1 1, width: 2 0 0) come in the
    // layer's curve_deltas unpacked, in packed chunks that cut across sequences, and mixed.
    std::string x = Wire().uint(1, 1).out;  // scale 1
    std::string deltas = Wire()
                             .uint(12, zigzag(10))
                             .uint(12, zigzag(5))
                             .bytes(12, packed({zigzag(-3), zigzag(7)}))
                             .bytes(12, packed({zigzag(1), zigzag(1)}))
                             .uint(12, zigzag(2))
                             .bytes(12, packed({zigzag(0), zigzag(0)}))
                             .out;
    std::string color =
        Wire().uint(10, zigzag(10) << 5).bytes(10, packed({zigzag(20) << 5, zigzag(30) << 5})).uint(10, 2 * 32).out;
    std::string edge = Wire().uint(1, 4).uint(4, 1).bytes(7, x).uint(12, 3).out + color;
    std::string payload = Wire().bytes(4, Wire().bytes(5, edge).out + deltas).out;
    expectLikeLibprotobuf(payload, "unpacked");
    Read r = decode(wrap(payload));
    ASSERT_TRUE(r.result.ok()) << test::dump(r.diags);
    EXPECT_FALSE(r.diags.hasErrors()) << test::dump(r.diags);
    const KeyEdge& e = r.result.document.layers[0].keyEdges[0];
    ASSERT_EQ(e.curve.size(), 3u);
    EXPECT_EQ(e.curve[0].x, 1.0);  // scale 1: 10 / 10
    EXPECT_EQ(e.curve[1].x, 1.5);
    EXPECT_EQ(e.curve[2].x, 1.2);
    EXPECT_EQ(e.curve[2].y, 9.0);
    EXPECT_EQ(e.curve[2].width, 2.0);
    EXPECT_EQ(e.color.r, 10.0);
    EXPECT_EQ(e.color.g, 20.0);
    EXPECT_EQ(e.color.b, 30.0);
    EXPECT_EQ(e.color.a, 1.0);  // 2 * 32: n = 1 (zigzag 2), k = 0
}

TEST(BinaryWire, RepeatedSubMessagesMergeAndTheLastScalarWins) {
    // curve_x in two occurrences: the first gives a scale, the second another (the last wins); the
    // id is written twice (the last wins); time as a decimal then raw (the oneof's last member
    // wins); extras in two occurrences merge their attributes.
    std::string edge = Wire()
                           .uint(1, 3)
                           .uint(1, 8)
                           .uint(2, (zigzag(5) << 5) | 0)
                           .fixed64(3, 2.5)
                           .uint(4, 1)
                           .bytes(7, Wire().uint(1, 1).out)
                           .bytes(7, Wire().uint(1, 2).out)
                           .uint(12, 1)
                           .bytes(15, Wire().bytes(1, Wire().bytes(1, "ext:a").bytes(2, "1").out).out)
                           .bytes(15, Wire().bytes(1, Wire().bytes(1, "ext:b").bytes(2, "2").out).out)
                           .out;
    std::string payload =
        Wire().bytes(4, Wire().bytes(5, edge).bytes(12, packed({zigzag(125), zigzag(3), zigzag(1)})).out).out +
        Wire().bytes(2, Wire().uint(5, zigzag(30) << 5).out).bytes(2, Wire().uint(7, 1).out).out;
    expectLikeLibprotobuf(payload, "merged");
    Read r = decode(wrap(payload));
    ASSERT_TRUE(r.result.ok()) << test::dump(r.diags);
    EXPECT_FALSE(r.diags.hasErrors()) << test::dump(r.diags);
    const KeyEdge& e = r.result.document.layers[0].keyEdges[0];
    EXPECT_EQ(e.id, 8u);
    EXPECT_EQ(e.time, 2.5);
    ASSERT_EQ(e.curve.size(), 1u);
    EXPECT_EQ(e.curve[0].x, 1.25);
    ASSERT_EQ(e.extras.attributes.size(), 2u);
    EXPECT_EQ(e.extras.attributes[1].name, "ext:b");
    // Playback in two occurrences: fps from the first, mode from the second.
    ASSERT_TRUE(r.result.document.playback.has_value());
    EXPECT_EQ(r.result.document.playback->fps, 30.0);
    EXPECT_EQ(r.result.document.playback->mode, PlayMode::Loop);
    // A decimal after the raw value: the decimal wins.
    std::string edge2 = Wire().uint(1, 1).fixed64(3, 2.5).uint(2, (zigzag(7) << 5) | 0).uint(4, 1).out;
    Read r2 = decode(wrap(layerWith(Wire().bytes(5, edge2).out)));
    ASSERT_TRUE(r2.result.ok());
    EXPECT_EQ(r2.result.document.layers[0].keyEdges[0].time, 7.0);
}

TEST(BinaryWire, UnknownFieldsOfEveryWireTypeAreSkippedAndReported) {
    // Field 100 as a varint, 101 fixed64, 102 length-delimited, 103 a group (with a nested
    // group), 104 fixed32, in the document, a layer and a cell; in the cell also the known
    // field 1 (id) with the wrong wire type.
    std::string unknown = Wire()
                              .uint(100, 1)
                              .fixed64(101, 1.0)
                              .bytes(102, "xyz")
                              .group(103, Wire().uint(1, 5).group(2, Wire().fixed32(3, 9).out).out)
                              .fixed32(104, 7)
                              .out;
    std::string vertex =
        Wire().uint(1, 6).out + unknown + Wire().bytes(1, "not an id").uint(4, (zigzag(3) << 5) | 0).out;
    std::string payload = layerWith(Wire().bytes(4, vertex).out + unknown) + unknown;
    expectLikeLibprotobuf(payload, "unknown fields");
    Read r = decode(wrap(payload));
    ASSERT_TRUE(r.result.ok()) << test::dump(r.diags);
    EXPECT_EQ(r.result.document.layers[0].keyVertices[0].id, 6u);
    EXPECT_EQ(r.result.document.layers[0].keyVertices[0].position.x, 3.0);
    std::vector<std::string> paths;
    for (const Diagnostic& d : r.diags.items()) {
        EXPECT_EQ(d.code, Code::UnknownField) << test::dump(r.diags);
        const bool cell = d.location.path == "/layers[0]/key_vertices[0]";
        EXPECT_NE(d.message.find(cell ? "100, 101, 102, 103, 104, 1 are" : "100, 101, 102, 103, 104 are"),
                  std::string::npos)
            << d.message;
        paths.push_back(d.location.path);
    }
    EXPECT_EQ(paths, (std::vector<std::string>{"", "/layers[0]", "/layers[0]/key_vertices[0]"}));
    // Groups that do not close, or close with another number, and an end tag without a
    // start: malformed, as for libprotobuf.
    for (const std::string& bad : {Wire().tag(103, 3).uint(1, 5).out, Wire().tag(103, 3).tag(104, 4).out,
                                   Wire().tag(103, 4).out, Wire().tag(103, 6).out}) {
        std::string p = layerWith(Wire().bytes(4, Wire().uint(1, 6).out + bad).out);
        expectLikeLibprotobuf(p, "bad group");
        EXPECT_TRUE(test::hasCode(decode(wrap(p)).diags, Code::BadPayload));
    }
}

// Spec 10.4.5 rule 6: messages and groups nest at most 100 deep, counted from the document
// (level 0). Groups at the edge of the budget in a message at each level, read whole: the
// reader, libprotobuf's parse of the Document and the rule agree, and a malformed payload is
// narrowed down as spec 10.5.4 says (the group's own field at the document and layer levels,
// else its cell, else its layer, else the payload).
TEST(BinaryWire, GroupsNestWithinTheBudgetLeftAtTheirLevel) {
    auto groups = [](int n) {
        std::string g;
        for (int i = 0; i < n; ++i) g = Wire().group(100, g).out;
        return g;
    };
    const std::string vertex = Wire().uint(1, 1).out;
    const std::string attribute = Wire().bytes(1, "ext:a").bytes(2, "v").out;
    // The payload with the groups `g` in the place `what`, and the payload offset the
    // narrowing gives when it is malformed.
    auto payloadFor = [&](const std::string& what, const std::string& g, std::uint64_t& at) {
        const std::string v = Wire().bytes(4, vertex).out;
        at = layerWith(v).size();
        if (what == "document") return layerWith(v) + g;  // the group's tag
        at = 0;                                           // the payload itself
        if (what == "playback") return layerWith(v) + Wire().bytes(2, g).out;
        std::string layer;
        if (what == "layer") layer = v + g;
        else if (what == "background") layer = v + Wire().bytes(3, g).out;
        else if (what == "cell") layer = Wire().bytes(4, vertex + g).out;
        else if (what == "cell extras") layer = Wire().bytes(4, vertex + Wire().bytes(15, g).out).out;
        else if (what == "merged cell extras")
            layer = Wire().bytes(4, vertex + Wire().bytes(15, "").bytes(15, g).out).out;
        else if (what == "cell attribute")
            layer = Wire().bytes(4, vertex + Wire().bytes(15, Wire().bytes(1, attribute + g).out).out).out;
        else if (what == "key face cycle") layer = Wire().bytes(6, vertex + Wire().bytes(4, g).out).out;
        else if (what == "animated cycle") layer = Wire().bytes(9, vertex + Wire().bytes(4, g).out).out;
        const std::string payload = layerWith(layer);
        const std::uint64_t layerAt = payload.size() - layer.size();  // the layer's first field
        // The group's tag; the layer's tag (offset 0); the cell's tag.
        at = what == "layer" ? layerAt + v.size() : what == "background" ? 0 : layerAt;
        return payload;
    };
    struct Case {
        const char* what;
        int level;         // of the message holding the groups
        const char* path;  // where a malformed payload is narrowed down to
    };
    const Case cases[] = {
        {"document", 0, ""},
        {"playback", 1, ""},
        {"layer", 1, "/layers[0]"},
        {"background", 2, "/layers[0]"},
        {"cell", 2, "/layers[0]/key_vertices[0]"},
        {"cell extras", 3, "/layers[0]/key_vertices[0]"},
        {"merged cell extras", 3, "/layers[0]/key_vertices[0]"},
        {"cell attribute", 4, "/layers[0]/key_vertices[0]"},
        {"key face cycle", 3, "/layers[0]/key_faces[0]"},
        {"animated cycle", 3, "/layers[0]/inbetween_faces[0]"},
    };
    for (const Case& c : cases)
        for (int n = 95; n <= 101; ++n) {
            const std::string what = std::string("groups ") + std::to_string(n) + " deep in a " + c.what;
            std::uint64_t at = 0;
            const std::string payload = payloadFor(c.what, groups(n), at);
            const bool wellFormed = c.level + n <= 100;  // the rule
            ASSERT_EQ(libprotobufParses(payload), wellFormed) << what;
            expectLikeLibprotobuf(payload, what);
            Read r = decode(wrap(payload));
            const bool bad = test::hasCode(r.diags, Code::BadPayload);
            EXPECT_EQ(bad, !wellFormed) << what << "\n" << test::dump(r.diags);
            if (bad == wellFormed) continue;
            if (wellFormed) {
                EXPECT_TRUE(r.result.ok()) << what << "\n" << test::dump(r.diags);
                continue;
            }
            EXPECT_EQ(r.diags.items().size(), 1u) << what << "\n" << test::dump(r.diags);
            EXPECT_EQ(r.diags.items()[0].location.path, c.path) << what;
            EXPECT_EQ(r.diags.items()[0].location.offset, kBinaryHeaderSize + at) << what;
        }
}

TEST(BinaryWire, MalformedPackedArraysAndOverlongTagsAreBadPayload) {
    const std::string tenContinuations(10, '\x80');
    for (const std::string& curve :
         {Wire().bytes(7, "\x80").out,                                     // a varint cut at the end of its array
          Wire().bytes(7, tenContinuations + std::string(1, '\x01')).out,  // an 11-byte varint
          Wire().bytes(3, "1234567").out,                                  // 7 bytes of doubles
          std::string("\x88\x80\x80\x80\x80\x00", 6)}) {                   // a 6-byte tag
        std::string edge = Wire().uint(1, 1).uint(4, 1).bytes(7, curve).out;
        std::string p = layerWith(Wire().bytes(5, edge).out);
        expectLikeLibprotobuf(p, "malformed");
        Read r = decode(wrap(p));
        ASSERT_TRUE(test::hasCode(r.diags, Code::BadPayload)) << test::dump(r.diags);
        EXPECT_EQ(r.diags.items().front().location.path, "/layers[0]/key_edges[0]");
        EXPECT_EQ(r.diags.items().front().location.offset, kBinaryHeaderSize + 2);
    }
    // The layer's curve_deltas cut inside a varint.
    std::string edge = Wire().uint(1, 1).uint(12, 1).out;
    std::string p = Wire().bytes(4, Wire().bytes(5, edge).bytes(12, "\x02\x02\x82").out).out;
    expectLikeLibprotobuf(p, "malformed deltas");
    Read r = decode(wrap(p));
    ASSERT_TRUE(test::hasCode(r.diags, Code::BadPayload)) << test::dump(r.diags);
    EXPECT_EQ(r.diags.items().size(), 1u);
}

TEST(BinaryWire, TrailingZeroDeltasAreLeftOut) {
    // A constant width and a stroke at a steady speed: their trailing deltas are 0.
    Document doc;
    doc.layers.emplace_back();
    LayerBuilder b(doc.layers[0]);
    std::vector<Sample> curve;
    for (int i = 0; i < 40; ++i) curve.push_back({1.5 + 0.25 * i, i < 20 ? 0.125 * i : 2.5, 3});
    Id a = b.keyVertex(0, {curve.front().x, curve.front().y}), c = b.keyVertex(0, {curve.back().x, curve.back().y});
    b.keyOpenEdge(0, a, c, curve, Color{});
    const std::string bytes = encode(doc);
    pb::Document m;
    ASSERT_TRUE(m.ParseFromString(payloadOf(bytes)));
    const pb::KeyEdge& e = m.layers(0).key_edges(0);
    EXPECT_EQ(e.samples(), 40u);
    EXPECT_EQ(e.curve_x().order(), 1u);  // second differences: x0, the step, zeros
    EXPECT_EQ(e.curve_x().kept(), 2u);
    EXPECT_EQ(e.curve_y().order(), 1u);  // y stops: 18 zero second differences at the end
    EXPECT_EQ(e.curve_y().kept(), 22u);
    EXPECT_EQ(e.curve_width().kept(), 1u);
    EXPECT_EQ(m.layers(0).curve_deltas_size(), 25);
    expectRoundTrip(doc, "trailing zeros");
    // `kept` not below the samples, raw doubles with `kept`, or more than 4 samples per
    // value present plus 4: BAD_FIELD.
    for (int bad = 0; bad < 3; ++bad) {
        pb::Document d = oneEdge();
        pb::KeyEdge* edge = d.mutable_layers(0)->mutable_key_edges(0);
        if (bad == 0) {
            edge->mutable_curve_x()->set_kept(1);
        } else if (bad == 1) {
            edge->mutable_curve_x()->add_raw(1.0);
            edge->mutable_curve_x()->set_kept(1);
        } else {
            edge->set_samples(17);  // 3 deltas present: at most 16
            for (pb::Numbers* n : {edge->mutable_curve_x(), edge->mutable_curve_y(), edge->mutable_curve_width()})
                n->set_kept(1);
        }
        Read r = decode(wrap(d));
        EXPECT_TRUE(test::hasCode(r.diags, Code::BadField)) << bad << test::dump(r.diags);
        EXPECT_TRUE(r.result.document.layers[0].keyEdges[0].curve.empty()) << bad;
    }
    // A huge sample count is caught before anything is allocated for it: beyond the sample
    // limit it is LIMIT_SAMPLES, whatever its other bounds say (10.4.2, 9.7 rule 1).
    pb::Document huge = oneEdge();
    pb::KeyEdge* edge = huge.mutable_layers(0)->mutable_key_edges(0);
    edge->set_samples(std::uint64_t{1} << 40);
    for (pb::Numbers* n : {edge->mutable_curve_x(), edge->mutable_curve_y(), edge->mutable_curve_width()})
        n->set_kept(1);
    Read r = decode(wrap(huge));
    EXPECT_TRUE(test::hasCode(r.diags, Code::LimitSamples)) << test::dump(r.diags);
    EXPECT_FALSE(test::hasCode(r.diags, Code::BadField)) << test::dump(r.diags);
    EXPECT_EQ(r.result.status, ReadStatus::LimitExceeded);
}

// Animated-cycle nodes (spec 10.4.3): label gaps with the orientation folded in, any labels.
TEST(BinaryWire, AnimatedCycleLabelsAreGapCoded) {
    Document doc;
    doc.layers.emplace_back();
    InbetweenFace f;
    f.id = 9;
    AnimatedCycle c;
    const NodeLabel labels[5] = {1, 2, 3, 0x7FFFFFFFu, 0};
    for (int i = 0; i < 5; ++i) {
        AnimatedCycleNode n;
        n.label = labels[i];
        n.cell = static_cast<Id>(10 + i);
        n.orientation = static_cast<Orientation>(i % 3);
        n.previous = i ? labels[i - 1] : kNullLabel;
        n.after = 0x7FFFFFFFu;
        c.nodes.push_back(n);
    }
    f.cycles.push_back(c);
    doc.layers[0].inbetweenFaces.push_back(f);
    doc.layers[0].order.push_back(CellRef{CellKind::InbetweenFace, 0});
    expectRoundTrip(doc, "animated cycle");
    pb::Document m;
    ASSERT_TRUE(m.ParseFromString(payloadOf(encode(doc))));
    const pb::AnimatedCycle& a = m.layers(0).inbetween_faces(0).cycles(0);
    ASSERT_EQ(a.nodes_size(), 30);
    EXPECT_EQ(a.nodes(0), 1u * 3 + 0);              // label 1: gap 1 from "before the first"
    EXPECT_EQ(a.nodes(6), 0u * 3 + 1);              // label 2: gap 0, forward
    EXPECT_EQ(a.nodes(12), 0u * 3 + 2);             // label 3: gap 0, backward
    EXPECT_EQ(a.nodes(24), 0x80000000ull * 3 + 1);  // label 0 after 2^31 - 1: gap 2^31 (mod 2^32)
    EXPECT_EQ(a.nodes(2), 0u);                      // previous: none
    EXPECT_EQ(a.nodes(8), 2u);                      // previous: label 1, + 1
}

// A value not exact at its sequence's scale is an exception (spec 10.4.2): the others keep
// the small scale.
TEST(BinaryWire, ExceptionsKeepTheScaleOfTheOtherValues) {
    Document doc;
    doc.layers.emplace_back();
    LayerBuilder b(doc.layers[0]);
    std::vector<Sample> curve;
    for (int i = 0; i < 30; ++i) curve.push_back({100.5 + (i * 7) % 11, 7.25, 1});
    curve[11].x = 111.5000001;  // irregular values: at scale 7 every delta would take 4 bytes
    curve[20].x = 120.123;
    b.keyClosedEdge(0, curve);
    expectRoundTrip(doc, "exceptions");
    pb::Document m;
    ASSERT_TRUE(m.ParseFromString(payloadOf(encode(doc))));
    const pb::Numbers& x = m.layers(0).key_edges(0).curve_x();
    EXPECT_EQ(x.scale(), 1u);
    ASSERT_EQ(x.exception_index_size(), 2);
    EXPECT_EQ(x.exception_index(0), 11u);
    EXPECT_EQ(x.exception_index(1), 8u);                                    // 20 = 11 + 1 + 8
    EXPECT_EQ(x.exception_value(1), (std::uint64_t{120123} * 2) << 5 | 3);  // 120.123: n 120123, k 3
}

#endif  // VAC_HAVE_BINARY
