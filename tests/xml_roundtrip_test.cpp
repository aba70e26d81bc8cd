// SPDX-License-Identifier: MIT
// The writer is canonical and lossless (spec 7.10): for every valid file, read -> write ->
// read gives an identical document, and writing again gives identical bytes.
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "test_util.hpp"
#include "vac/builder.hpp"
#include "vac/xml.hpp"

using namespace vac;

namespace {

void expectRoundTrip(const Document& doc, const std::string& name) {
    std::string first = vac::test::xmlOf(doc);
    Diagnostics d;
    ReadResult r = readXml(std::string_view(first), ReadOptions{}, d);
    ASSERT_TRUE(r.ok()) << name << "\n" << test::dump(d);
    EXPECT_FALSE(d.hasErrors()) << name << "\n" << test::dump(d);
    EXPECT_TRUE(r.document == doc) << name << ": the document read back differs";
    EXPECT_EQ(vac::test::xmlOf(r.document), first) << name << ": writing again changed the bytes";
}

}  // namespace

TEST(XmlRoundTrip, EveryValidConformanceFile) {
    auto files = test::filesIn("conformance/valid", ".vac");
    ASSERT_FALSE(files.empty());
    for (const std::string& f : files) {
        auto p = test::parseXml(test::readText(f));
        ASSERT_TRUE(p.result.ok()) << f;
        expectRoundTrip(p.result.document, f);
    }
}

TEST(XmlRoundTrip, KeepsEveryDoubleBitForBit) {
    std::mt19937_64 rng(12345);
    Document doc;
    doc.layers.emplace_back();
    LayerBuilder b(doc.layers[0]);
    std::vector<Sample> curve;
    auto randomDouble = [&] {
        // Any finite double: random bit patterns, rejecting NaN and infinities.
        for (;;) {
            std::uint64_t bits = rng();
            double v;
            std::memcpy(&v, &bits, sizeof v);
            if (std::isfinite(v)) return v;
        }
    };
    for (int i = 0; i < 2000; ++i) curve.push_back({randomDouble(), randomDouble(), randomDouble()});
    curve.push_back({-0.0, std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::max()});
    curve.push_back({0.1 + 0.2, 1e-310, -std::numeric_limits<double>::min()});
    b.keyClosedEdge(randomDouble(), curve);
    b.keyVertex(-0.0, {1.0 / 3.0, 2.0 / 3.0}, Color{1.0 / 3.0, 255, 0, 0.1});
    expectRoundTrip(doc, "random doubles");
}

TEST(XmlRoundTrip, KeepsStringsExtrasAndSettings) {
    Document doc;
    doc.versionMinor = 3;
    doc.meta.push_back({"title", "Tabs\tnewlines\nquotes\" <&> and unicode \xC3\xA9\xE2\x82\xAC"});
    doc.playback = Playback{0, 47, 12, PlayMode::Bounce, true, {}};
    doc.canvas = Canvas{300, 100, 300, 200, {}};
    doc.extras.attributes.push_back({"ext:owner", "me & you"});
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
    l.background = bg;
    LayerBuilder b(l);
    Id v = b.keyVertex(0, {0, 0});
    l.keyVertices[0].extras.attributes.push_back({"ext:weight", "3"});
    l.keyVertices[0].extras.elements.push_back("<ext:note a=\"1\">text &amp; more</ext:note>");
    b.keyFace(0, {steinerCycle(v), halfedgeCycle({forward(9), backward(9)}, -0.0)}, Color{}, WindingRule::Negative);
    expectRoundTrip(doc, "strings and extras");
    doc.layers.emplace_back();  // an empty second layer
    expectRoundTrip(doc, "two layers");
}

TEST(XmlRoundTrip, CanonicalBytesOfASmallDocument) {
    Document doc;
    doc.layers.emplace_back();
    LayerBuilder b(doc.layers[0]);
    Id a = b.keyVertex(0, {0, 0});
    Id c = b.keyVertex(0, {10, 0.5});
    b.keyOpenEdge(0, a, c, {{0, 0, 1}, {10, 0.5, 1.5}}, Color{255, 0, 0, 1});
    EXPECT_EQ(vac::test::xmlOf(doc),
              "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
              "<vac version=\"1.0\">\n"
              "  <layer>\n"
              "    <key-vertex id=\"0\" time=\"0\" position=\"0 0\"/>\n"
              "    <key-vertex id=\"1\" time=\"0\" position=\"10 0.5\"/>\n"
              "    <key-open-edge id=\"2\" time=\"0\" start=\"0\" end=\"1\" curve=\"0,0,1 10,0.5,1.5\" "
              "color=\"rgba(255,0,0,1)\"/>\n"
              "  </layer>\n"
              "</vac>\n");
}

// A model whose depth order is not a permutation of its cells (code or a binary file can make
// one, BAD_DEPTH_ORDER) is written without reading out of bounds and without losing a cell
// (7.10; fuzz: the binary reader kept such an order and the XML writer overflowed).
// XML lists cells in depth order: an order that is not a permutation of the cells cannot be
// written faithfully and is refused, nothing written (spec 7.10, 7.11).
TEST(XmlRoundTrip, OrderThatIsNotAPermutationIsRefused) {
    vac::Document doc;
    doc.layers.emplace_back();
    vac::LayerBuilder b(doc.layers[0]);
    b.keyVertex(0, {0, 0});
    b.keyVertex(0, {1, 0});
    b.keyVertex(0, {2, 0});
    auto& order = doc.layers[0].order;
    order = {order[2], order[0], order[2], vac::CellRef{vac::CellKind::KeyEdge, 7}};  // v2 missing
    std::string xml;
    vac::WriteResult w = vac::writeXml(doc, xml);
    EXPECT_FALSE(w.ok());
    EXPECT_TRUE(w.has(vac::Code::UnwritableDepthOrder)) << w.message();
    EXPECT_TRUE(xml.empty());
}
