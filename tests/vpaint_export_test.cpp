// SPDX-License-Identifier: MIT
// The .vec exporter (spec/interop-vpaint.md, A.3): the torus round trip, what strict and
// lossy export do with content .vec cannot hold, and a large generated file.
#include <chrono>
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "vac/builder.hpp"
#include "vac/io.hpp"
#include "vac/validate.hpp"
#include "vac/xml.hpp"
#include "vpaint_util.hpp"

using namespace vac;

namespace {

Document importTorus() {
    test::VecParsed p = test::importVecFile(test::torusPath("1.6"));
    EXPECT_TRUE(p.result.ok()) << test::dump(p.diags);
    return p.result.document;
}

Document reimport(const std::string& vec, Diagnostics& d) {
    ReadResult r = readVec(std::vector<char>(vec.begin(), vec.end()), ReadOptions{}, d);
    EXPECT_TRUE(r.ok()) << test::dump(d);
    if (r.ok()) validate(r.document, ValidateOptions{}, d, &r.sourceMap);
    return r.document;
}

bool contains(const std::vector<std::string>& v, const std::string& needle) {
    for (const std::string& s : v)
        if (s.find(needle) != std::string::npos) return true;
    return false;
}

// A copy of every cell of `from`, every id and reference shifted by `by`.
void appendShifted(Layer& to, const Layer& from, Id by) {
    auto hs = [&](std::vector<Halfedge> v) {
        for (Halfedge& h : v) h.edge += by;
        return v;
    };
    auto ids = [&](std::vector<Id> v) {
        for (Id& i : v) i += by;
        return v;
    };
    LayerBuilder b(to);
    for (CellRef r : from.order) {
        switch (r.kind) {
            case CellKind::KeyVertex: {
                KeyVertex c = from.keyVertices[r.index];
                c.id += by;
                b.add(c);
                break;
            }
            case CellKind::KeyEdge: {
                KeyEdge c = from.keyEdges[r.index];
                c.id += by;
                c.start += by;
                c.end += by;
                b.add(c);
                break;
            }
            case CellKind::KeyFace: {
                KeyFace c = from.keyFaces[r.index];
                c.id += by;
                for (Cycle& y : c.cycles) {
                    y.vertex += by;
                    y.halfedges = hs(y.halfedges);
                }
                b.add(c);
                break;
            }
            case CellKind::InbetweenVertex: {
                InbetweenVertex c = from.inbetweenVertices[r.index];
                c.id += by;
                c.before += by;
                c.after += by;
                b.add(c);
                break;
            }
            case CellKind::InbetweenEdge: {
                InbetweenEdge c = from.inbetweenEdges[r.index];
                c.id += by;
                for (Path* p : {&c.beforePath, &c.afterPath}) {
                    p->vertex += by;
                    p->halfedges = hs(p->halfedges);
                }
                for (Cycle* y : {&c.beforeCycle, &c.afterCycle}) {
                    y->vertex += by;
                    y->halfedges = hs(y->halfedges);
                }
                c.start.vertices = ids(c.start.vertices);
                c.end.vertices = ids(c.end.vertices);
                b.add(c);
                break;
            }
            case CellKind::InbetweenFace: {
                InbetweenFace c = from.inbetweenFaces[r.index];
                c.id += by;
                c.beforeFaces = ids(c.beforeFaces);
                c.afterFaces = ids(c.afterFaces);
                for (AnimatedCycle& a : c.cycles)
                    for (AnimatedCycleNode& n : a.nodes) n.cell += by;
                b.add(c);
                break;
            }
        }
    }
}

std::string bigVec(const Document& torus, int copies) {
    Document big = torus;
    big.layers[0] = Layer{};
    big.layers[0].background = torus.layers[0].background;
    for (int k = 0; k < copies; ++k) appendShifted(big.layers[0], torus.layers[0], static_cast<Id>(100 * k));
    std::string out;
    VecWriteReport rep;
    EXPECT_TRUE(writeVec(big, WriteOptions{}, out, &rep).ok());
    return out;
}

double importSeconds(const std::string& text, std::size_t& cells) {
    auto t0 = std::chrono::steady_clock::now();
    Diagnostics d;
    ReadResult r = readVec(std::vector<char>(text.begin(), text.end()), ReadOptions{}, d);
    auto t1 = std::chrono::steady_clock::now();
    EXPECT_TRUE(r.ok());
    EXPECT_FALSE(d.hasErrors()) << test::dump(d);
    cells = r.document.cellCount();
    return std::chrono::duration<double>(t1 - t0).count();
}

}  // namespace

// A.3: .vec -> .vac -> .vec -> .vac gives the identical .vac document, and the second .vec
// is byte for byte the first.
TEST(VpaintExport, TorusRoundTrip) {
    VAC_REQUIRE_TORUS();
    Document a = importTorus();
    std::string xml1 = vac::test::xmlOf(a);
    test::Parsed viaXml = test::parseXml(xml1);
    ASSERT_TRUE(viaXml.result.ok());
    ASSERT_TRUE(viaXml.result.document == a);

    std::string vec1;
    VecWriteReport rep;
    ASSERT_TRUE(writeVec(viaXml.result.document, WriteOptions{}, vec1, &rep).ok());
    EXPECT_EQ(rep.version, "1.6");
    EXPECT_TRUE(rep.lost.empty()) << rep.lost.front();
    Diagnostics d;
    Document b = reimport(vec1, d);
    EXPECT_FALSE(d.hasErrors()) << test::dump(d);
    EXPECT_EQ(d.count(Severity::Warning), 0u) << test::dump(d);
    EXPECT_TRUE(b == a);
    EXPECT_EQ(vac::test::xmlOf(b), xml1);
    std::string vec2;
    std::string error;
    ASSERT_TRUE(writeVec(b, WriteOptions{}, vec2).ok());
    EXPECT_EQ(vec2, vec1);
}

// VPaint's own curves need no extra samples: the torus curves are written unchanged.
TEST(VpaintExport, TorusCurvesNotDensified) {
    VAC_REQUIRE_TORUS();
    Document a = importTorus();
    std::string out;
    VecWriteReport rep;
    ASSERT_TRUE(writeVec(a, WriteOptions{}, out, &rep).ok());
    EXPECT_FALSE(contains(rep.notes, "extra samples"));
    EXPECT_NE(out.find("xywdense(5 374.316,155.509,3 "), std::string::npos);
}

TEST(VpaintExport, StrictRefusesWhatVecCannotSay) {
    Document d;
    d.layers.emplace_back();
    LayerBuilder b(d.layers[0]);
    Id v1 = b.keyVertex(0.5, {0, 0});
    Id v2 = b.keyVertex(0.5, {10, 0});
    b.keyOpenEdge(0.5, v1, v2, {{0, 0, 1}, {10, 0, 1}});
    std::vector<Sample> loop = {{0, 0, 1}, {4, 0, 1}, {4, 4, 1}, {0, 0, 1}};
    Id c0 = b.keyClosedEdge(0, loop);
    Id c1 = b.keyClosedEdge(10, loop);
    b.keyFace(0, {Cycle{{{c0, true}}, 0, 0.0}}, {}, WindingRule::NonZero);
    Cycle before{{{c0, true}}, 0, 0.5};
    b.inbetweenClosedEdge(before, Cycle{{{c1, true}}, 0, 0.0});
    std::string out, error;
    WriteResult refusal = writeVec(d, WriteOptions{}, out);
    EXPECT_FALSE(refusal.ok());
    error = refusal.message();
    EXPECT_NE(error.find("whole frames"), std::string::npos) << error;
    EXPECT_NE(error.find("winding"), std::string::npos) << error;
    EXPECT_NE(error.find("before cycles"), std::string::npos) << error;
    EXPECT_TRUE(out.empty());

    WriteOptions lossy;
    lossy.lossy = true;
    VecWriteReport rep;
    ASSERT_TRUE(writeVec(d, lossy, out, &rep).ok());
    EXPECT_TRUE(contains(rep.lost, "whole frames"));
    EXPECT_TRUE(contains(rep.lost, "winding"));
    EXPECT_TRUE(contains(rep.lost, "before cycles"));
    Diagnostics diags;
    Document back = reimport(out, diags);
    ASSERT_EQ(back.layers.size(), 1u);
    EXPECT_EQ(back.layers[0].keyVertices[0].time, 1.0);  // 0.5 rounds away from zero
    EXPECT_EQ(back.layers[0].keyFaces[0].winding, WindingRule::EvenOdd);
    EXPECT_EQ(back.layers[0].inbetweenEdges[0].beforeCycle.s0, 0.0);
}

TEST(VpaintExport, NonFiniteIsAnErrorEvenWhenLossy) {
    Document d;
    d.layers.emplace_back();
    LayerBuilder b(d.layers[0]);
    b.keyVertex(0, {std::nan(""), 0});
    WriteOptions lossy;
    lossy.lossy = true;
    std::string out;
    VecWriteReport rep;
    WriteResult w = writeVec(d, lossy, out, &rep);
    EXPECT_FALSE(w.ok());
    EXPECT_NE(w.message().find("not finite"), std::string::npos);
}

TEST(VpaintExport, SeveralLayersWrite17) {
    test::VecParsed p = test::importVecFile(test::sourcePath("conformance/vpaint/valid/several-layers.vec"));
    ASSERT_TRUE(p.result.ok());
    std::string out;
    VecWriteReport rep;
    ASSERT_TRUE(writeVec(p.result.document, WriteOptions{}, out, &rep).ok());
    EXPECT_EQ(rep.version, "1.7");
    EXPECT_TRUE(contains(rep.notes, "2 layers"));
    Diagnostics d;
    Document back = reimport(out, d);
    EXPECT_FALSE(d.hasErrors()) << test::dump(d);
    ASSERT_EQ(back.layers.size(), 2u);
    EXPECT_EQ(back.layers[1].name, "Front");
    EXPECT_FALSE(back.layers[1].visible);
}

// Curves with long segments get samples on the same straight line, at most 5 and more than
// 2.5 apart, so that VPaint's load-time resampling leaves them alone.
TEST(VpaintExport, DensifiesLongSegments) {
    test::Parsed p = test::parseXml(test::readText(test::sourcePath("conformance/valid/inbetween-cells.vac")));
    ASSERT_TRUE(p.result.ok());
    std::string out;
    VecWriteReport rep;
    ASSERT_TRUE(writeVec(p.result.document, WriteOptions{}, out, &rep).ok());
    EXPECT_TRUE(contains(rep.notes, "extra samples"));
    Diagnostics d;
    Document back = reimport(out, d);
    EXPECT_FALSE(d.hasErrors()) << test::dump(d);
    for (const KeyEdge& e : back.layers[0].keyEdges)
        for (std::size_t k = 1; k < e.curve.size(); ++k) {
            double len = std::hypot(e.curve[k].x - e.curve[k - 1].x, e.curve[k].y - e.curve[k - 1].y);
            EXPECT_LE(len, 5.0 + 1e-9) << "edge " << e.id;
            EXPECT_GT(len, 2.5) << "edge " << e.id;
        }
    // The after cycle's starting point travels as cycleoffset.
    EXPECT_NE(out.find("cycleoffset=\"0.25\""), std::string::npos);
    EXPECT_EQ(back.layers[0].inbetweenEdges[1].afterCycle.s0, 0.25);
    // Without densify, the samples are written as they are.
    WriteOptions raw;
    raw.densify = false;
    ASSERT_TRUE(writeVec(p.result.document, raw, out, &rep).ok());
    Diagnostics d2;
    Document same = reimport(out, d2);
    EXPECT_TRUE(same.layers[0].keyEdges[0].curve == p.result.document.layers[0].keyEdges[0].curve);
}

TEST(VpaintExport, KeyCellsConformanceFileNeedsLossy) {
    test::Parsed p = test::parseXml(test::readText(test::sourcePath("conformance/valid/key-cells.vac")));
    ASSERT_TRUE(p.result.ok());
    std::string out, error;
    WriteResult refusal = writeVec(p.result.document, WriteOptions{}, out);
    EXPECT_FALSE(refusal.ok());
    error = refusal.message();
    EXPECT_NE(error.find("winding"), std::string::npos);
    WriteOptions lossy;
    lossy.lossy = true;
    VecWriteReport rep;
    ASSERT_TRUE(writeVec(p.result.document, lossy, out, &rep).ok());
    EXPECT_TRUE(contains(rep.lost, "meta"));
    Diagnostics d;
    Document back = reimport(out, d);
    EXPECT_FALSE(d.hasErrors()) << test::dump(d);
    EXPECT_EQ(back.layers[0].name, "Key cells");
    EXPECT_EQ(back.layers[0].cellCount(), p.result.document.layers[0].cellCount());
}

TEST(VpaintExport, ExtrasTravelUnlessTheirNameIsTaken) {
    test::VecParsed p = test::importVecText(
        "<vec version=\"1.6\"><playback/><canvas/><layer><objects>"
        "<vertex id=\"1\" position=\"0 0\" weight=\"3\"><note>hi</note></vertex>"
        "</objects></layer></vec>");
    ASSERT_TRUE(p.result.ok());
    Document doc = p.result.document;
    std::string out;
    VecWriteReport rep;
    ASSERT_TRUE(writeVec(doc, WriteOptions{}, out, &rep).ok());
    Diagnostics d;
    Document back = reimport(out, d);
    EXPECT_TRUE(back.layers[0].keyVertices[0].extras == doc.layers[0].keyVertices[0].extras);

    doc.layers[0].keyVertices[0].extras.attributes.push_back({"position", "9 9"});
    // Strict export refuses to drop it (A.3.2); the lossy one drops it and says so.
    WriteResult w = writeVec(doc, WriteOptions{}, out, &rep);
    EXPECT_FALSE(w.ok());
    EXPECT_NE(w.message().find("kept attributes"), std::string::npos) << w.message();
    WriteOptions lossy;
    lossy.lossy = true;
    ASSERT_TRUE(writeVec(doc, lossy, out, &rep).ok());
    EXPECT_TRUE(contains(rep.lost, "kept attributes"));
    Diagnostics d2;
    Document again = reimport(out, d2);
    EXPECT_TRUE(again.layers[0].keyVertices[0].position == (Vec2{0, 0}));
}

TEST(VpaintExport, ThroughTheIoEntryPoint) {
    VAC_REQUIRE_TORUS();
    Document a = importTorus();
    WriteOptions w;
    w.format = Format::Vec;
    std::string out, error;
    ASSERT_TRUE(encodeDocument(a, w, out).ok());
    EXPECT_EQ(detectFormat(out.data(), out.size()), Format::Vec);
    Diagnostics d;
    Format f = Format::Unknown;
    ReadResult r = readDocument(std::vector<char>(out.begin(), out.end()), ReadOptions{}, d, &f);
    EXPECT_EQ(f, Format::Vec);
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(r.document == a);
}

// Real files are much larger than torus: 400 shifted copies of it (19600 cells, 205600
// samples) import in about linear time.
TEST(VpaintImport, LargeGeneratedFileIsLinear) {
    VAC_REQUIRE_TORUS();
    Document torus = importTorus();
    std::string small = bigVec(torus, 100);
    std::string large = bigVec(torus, 400);
    std::size_t smallCells = 0, largeCells = 0;
    double ts = importSeconds(small, smallCells);
    double tl = importSeconds(large, largeCells);
    // Again, to reduce noise from other processes on the machine: keep the best.
    ts = std::min(ts, importSeconds(small, smallCells));
    tl = std::min(tl, importSeconds(large, largeCells));
    EXPECT_EQ(smallCells, 4900u);
    EXPECT_EQ(largeCells, 19600u);
    std::printf("[ figures  ] .vec import: %zu cells (%zu bytes) in %.3f s; %zu cells (%zu bytes) in %.3f s\n",
                smallCells, small.size(), ts, largeCells, large.size(), tl);
    RecordProperty("import_seconds_19600_cells", std::to_string(tl));
    // Quadratic behaviour would make 4x the input 16x slower; linear makes it 4x. The bound
    // sits between the two with room for a busy machine (no absolute time: sanitizer builds
    // are many times slower).
    EXPECT_LT(tl, 10.0 * ts + 0.05);
}

TEST(VpaintExport, HugeSegmentsAreNotDensifiedWithoutBound) {
    Document d;
    d.layers.emplace_back();
    LayerBuilder b(d.layers[0]);
    Id v1 = b.keyVertex(0, {0, 0});
    Id v2 = b.keyVertex(0, {1e12, 0});
    b.keyOpenEdge(0, v1, v2, {{0, 0, 1}, {1e12, 0, 1}});
    std::string out;
    VecWriteReport rep;
    ASSERT_TRUE(writeVec(d, WriteOptions{}, out, &rep).ok());
    EXPECT_TRUE(contains(rep.notes, "too long"));
    EXPECT_LT(out.size(), 4000u);
}

// The budget is per document (A.3.4): many curves that each fit in it do not add up past it
// (a fuzz input of 8 KB exported as hundreds of MB before).
TEST(VpaintExport, DensifyingHasOneBudgetPerDocument) {
    Document d;
    d.layers.emplace_back();
    LayerBuilder b(d.layers[0]);
    for (int i = 0; i < 40; ++i) {
        double y = i * 10.0;
        Id v1 = b.keyVertex(0, {0, y}), v2 = b.keyVertex(0, {2e4, y});  // 4000 samples each
        b.keyOpenEdge(0, v1, v2, {{0, y, 1}, {2e4, y, 1}});
    }
    std::string out;
    VecWriteReport rep;
    ASSERT_TRUE(writeVec(d, WriteOptions{}, out, &rep).ok());
    EXPECT_TRUE(contains(rep.notes, "extra samples"));
    EXPECT_TRUE(contains(rep.notes, "too long"));
    Diagnostics diags;
    Document back = reimport(out, diags);
    std::size_t samples = 0;
    for (const KeyEdge& e : back.layers[0].keyEdges) samples += e.curve.size();
    // The budget is 10^4 + 64 * 80 samples: three curves are densified, no more.
    EXPECT_GT(samples, 3u * 4000u);
    EXPECT_LE(samples, 10000u + 64u * 80u + 80u);
}
