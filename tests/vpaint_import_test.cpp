// SPDX-License-Identifier: MIT
// The .vec importer (spec/interop-vpaint.md, A.2): both shared torus files, the conformance
// files of conformance/vpaint, VPaint's value syntaxes, and a large generated file.
#include <algorithm>
#include <chrono>
#include <map>
#include <regex>

#include <gtest/gtest.h>

#include "vac/io.hpp"
#include "vac/query.hpp"
#include "vac/validate.hpp"
#include "vac/xml.hpp"
#include "vpaint_util.hpp"

using namespace vac;

namespace {

std::size_t countType(const Layer& l, CellType t) {
    std::size_t n = 0;
    for (CellRef r : l.order) n += l.typeOf(r) == t;
    return n;
}

const AnimatedCycleNode* nodeByLabel(const AnimatedCycle& c, NodeLabel label) {
    for (const AnimatedCycleNode& n : c.nodes)
        if (n.label == label) return &n;
    return nullptr;
}

// Does the node's cell lie entirely after / before t (VPaint's time search, reference 3.1)?
bool entirelyAfter(const Layer& l, const IdIndex& idx, Id cell, double t) {
    CellRef r = *idx.find(cell);
    TimeSpan s = *timeSpan(l, idx, r);
    return isKey(r.kind) ? s.first > t : s.first >= t;
}
bool entirelyBefore(const Layer& l, const IdIndex& idx, Id cell, double t) {
    CellRef r = *idx.find(cell);
    TimeSpan s = *timeSpan(l, idx, r);
    return isKey(r.kind) ? s.last < t : s.last <= t;
}

// Our convention (and VPaint HEAD's): from n0, walk before/after towards t.
const AnimatedCycleNode* findFromFirst(const Layer& l, const IdIndex& idx, const AnimatedCycle& c, double t) {
    const AnimatedCycleNode* n = &c.nodes.front();
    for (std::size_t step = 0; n && step <= c.nodes.size(); ++step) {
        if (existsAt(l, idx, *idx.find(n->cell), t)) return n;
        if (entirelyAfter(l, idx, n->cell, t)) n = n->before == kNullLabel ? nullptr : nodeByLabel(c, n->before);
        else if (entirelyBefore(l, idx, n->cell, t)) n = n->after == kNullLabel ? nullptr : nodeByLabel(c, n->after);
        else return nullptr;
    }
    return nullptr;
}

// VPaint 1.6/1.7: go back to the earliest node through `before`, then walk `after` only.
const AnimatedCycleNode* findFromEarliest(const Layer& l, const IdIndex& idx, const AnimatedCycle& c, double t) {
    const AnimatedCycleNode* n = &c.nodes.front();
    for (std::size_t step = 0; n->before != kNullLabel && step <= c.nodes.size(); ++step) n = nodeByLabel(c, n->before);
    for (std::size_t step = 0; n && step <= c.nodes.size(); ++step) {
        if (existsAt(l, idx, *idx.find(n->cell), t)) return n;
        n = n->after == kNullLabel ? nullptr : nodeByLabel(c, n->after);
    }
    return nullptr;
}

// The nodes whose cells exist at t (AC17: they form one next-orbit).
std::vector<NodeLabel> existingAt(const Layer& l, const IdIndex& idx, const AnimatedCycle& c, double t) {
    std::vector<NodeLabel> v;
    for (const AnimatedCycleNode& n : c.nodes)
        if (existsAt(l, idx, *idx.find(n.cell), t)) v.push_back(n.label);
    return v;
}

// Both root conventions reach a node of the existing set at every quarter frame of the face.
void expectBothConventionsWork(const Layer& l, const InbetweenFace& f) {
    IdIndex idx(l);
    CellRef fr = *idx.find(f.id);
    TimeSpan life = *timeSpan(l, idx, fr);
    for (const AnimatedCycle& c : f.cycles) {
        for (double t = life.first + 0.25; t < life.last; t += 0.25) {
            const AnimatedCycleNode* a = findFromFirst(l, idx, c, t);
            const AnimatedCycleNode* b = findFromEarliest(l, idx, c, t);
            ASSERT_NE(a, nullptr) << "face " << f.id << " t=" << t;
            ASSERT_NE(b, nullptr) << "face " << f.id << " t=" << t;
            std::vector<NodeLabel> alive = existingAt(l, idx, c, t);
            EXPECT_NE(std::find(alive.begin(), alive.end(), a->label), alive.end());
            EXPECT_NE(std::find(alive.begin(), alive.end(), b->label), alive.end());
        }
    }
}

test::VecParsed importValid(const std::string& path) {
    test::VecParsed p = test::importVecFile(path);
    EXPECT_TRUE(p.result.ok()) << path << "\n" << test::dump(p.diags);
    if (p.result.ok()) validate(p.result.document, ValidateOptions{}, p.diags, &p.result.sourceMap);
    EXPECT_FALSE(p.diags.hasErrors()) << path << "\n" << test::dump(p.diags);
    return p;
}

}  // namespace

// A.2: both torus files import, validate, and give the identical document.
TEST(VpaintImport, TorusBothVersionsIdentical) {
    VAC_REQUIRE_TORUS();
    test::VecParsed a = importValid(test::torusPath("1.0"));
    test::VecParsed b = importValid(test::torusPath("1.6"));
    EXPECT_EQ(a.info.major, 1u);
    EXPECT_EQ(a.info.minor, 0u);
    EXPECT_TRUE(a.info.format10);
    EXPECT_EQ(b.info.version, "1.6");
    EXPECT_FALSE(b.info.format10);
    EXPECT_EQ(a.diags.count(Severity::Warning), 0u) << test::dump(a.diags);
    EXPECT_EQ(b.diags.count(Severity::Warning), 0u) << test::dump(b.diags);
    EXPECT_TRUE(a.result.document == b.result.document);
    EXPECT_EQ(vac::test::xmlOf(a.result.document), vac::test::xmlOf(b.result.document));
}

TEST(VpaintImport, TorusCellsByType) {
    VAC_REQUIRE_TORUS();
    test::VecParsed p = importValid(test::torusPath("1.6"));
    const Document& d = p.result.document;
    ASSERT_EQ(d.layers.size(), 1u);
    const Layer& l = d.layers[0];
    EXPECT_EQ(l.cellCount(), 49u);
    EXPECT_EQ(countType(l, CellType::KeyVertex), 11u);
    EXPECT_EQ(countType(l, CellType::KeyOpenEdge), 10u);
    EXPECT_EQ(countType(l, CellType::KeyClosedEdge), 3u);
    EXPECT_EQ(countType(l, CellType::KeyFace), 2u);
    EXPECT_EQ(countType(l, CellType::InbetweenVertex), 10u);
    EXPECT_EQ(countType(l, CellType::InbetweenOpenEdge), 9u);
    EXPECT_EQ(countType(l, CellType::InbetweenClosedEdge), 3u);
    EXPECT_EQ(countType(l, CellType::InbetweenFace), 1u);
    ASSERT_EQ(l.inbetweenFaces.size(), 1u);
    ASSERT_EQ(l.inbetweenFaces[0].cycles.size(), 2u);
    EXPECT_EQ(l.inbetweenFaces[0].cycles[0].nodes.size(), 3u);
    EXPECT_EQ(l.inbetweenFaces[0].cycles[1].nodes.size(), 53u);
    std::size_t samples = 0;
    for (const KeyEdge& e : l.keyEdges) samples += e.curve.size();
    EXPECT_EQ(samples, 514u);
    EXPECT_EQ(keyTimes(l), (std::vector<double>{0, 7, 14, 23, 47}));
}

TEST(VpaintImport, TorusDetails) {
    VAC_REQUIRE_TORUS();
    test::VecParsed p = importValid(test::torusPath("1.6"));
    const Document& d = p.result.document;
    ASSERT_TRUE(d.playback && d.canvas);
    EXPECT_EQ(d.playback->start, 0.0);
    EXPECT_EQ(d.playback->end, 47.0);
    EXPECT_EQ(d.playback->fps, 12.0);
    EXPECT_EQ(d.playback->mode, PlayMode::Bounce);
    EXPECT_TRUE(d.playback->subframes);
    EXPECT_EQ(d.canvas->x, 300.0);
    EXPECT_EQ(d.canvas->y, 100.0);
    EXPECT_EQ(d.canvas->width, 300.0);
    EXPECT_EQ(d.canvas->height, 200.0);
    const Layer& l = d.layers[0];
    ASSERT_TRUE(l.background);
    EXPECT_TRUE(l.background->color == (Color{255, 255, 255, 1}));
    EXPECT_TRUE(l.background->cover);
    IdIndex idx(l);

    // Depth order is file order: the inbetween face first (bottom), then edge 73, face 75.
    ASSERT_GE(l.order.size(), 3u);
    EXPECT_EQ(l.idOf(l.order[0]), 76u);
    EXPECT_EQ(l.idOf(l.order[1]), 73u);
    EXPECT_EQ(l.idOf(l.order[2]), 75u);

    // The inbetween face 76 and its first animated cycle (reference 1.13, worked example).
    const InbetweenFace& f = l.inbetweenFaces[idx.find(76)->index];
    EXPECT_EQ(f.beforeFaces, std::vector<Id>{74});
    EXPECT_EQ(f.afterFaces, std::vector<Id>{75});
    EXPECT_TRUE(f.color == (Color{190, 230, 255, 1}));
    const AnimatedCycle& c0 = f.cycles[0];
    EXPECT_TRUE(c0.nodes[0] == (AnimatedCycleNode{1, 73, Orientation::Forward, 1, 1, 2, kNullLabel}));
    EXPECT_TRUE(c0.nodes[1] == (AnimatedCycleNode{2, 71, Orientation::Forward, 2, 2, 3, 1}));
    EXPECT_TRUE(c0.nodes[2] == (AnimatedCycleNode{3, 72, Orientation::Forward, 3, 3, kNullLabel, 2}));
    // Vertex nodes carry no orientation, edge nodes always one.
    const AnimatedCycle& c1 = f.cycles[1];
    EXPECT_TRUE(c1.nodes[0] == (AnimatedCycleNode{1, 32, Orientation::None, 32, 29, 8, 28}));
    EXPECT_TRUE(c1.nodes[2] == (AnimatedCycleNode{3, 15, Orientation::Backward, 8, 42, 30, 37}));
    for (const AnimatedCycle& c : f.cycles)
        for (const AnimatedCycleNode& n : c.nodes) {
            CellRef r = *idx.find(n.cell);
            EXPECT_EQ(spatialDimension(r.kind) == 1, n.orientation != Orientation::None) << "node " << n.label;
        }

    // Closed inbetween edge 73: [71+] at 7 -> [1+] at 47, no offset.
    const InbetweenEdge& e73 = l.inbetweenEdges[idx.find(73)->index];
    EXPECT_TRUE(e73.closed);
    EXPECT_EQ(e73.beforeCycle.halfedges, (std::vector<Halfedge>{{71, true}}));
    EXPECT_EQ(e73.afterCycle.halfedges, (std::vector<Halfedge>{{1, true}}));
    EXPECT_EQ(e73.afterCycle.s0, 0.0);
    TimeSpan s73 = *timeSpan(l, idx, *idx.find(73));
    EXPECT_EQ(s73.first, 7.0);
    EXPECT_EQ(s73.last, 47.0);

    // Key face 75 at 47 with two cycles (outer boundary and hole).
    const KeyFace& f75 = l.keyFaces[idx.find(75)->index];
    EXPECT_EQ(f75.time, 47.0);
    ASSERT_EQ(f75.cycles.size(), 2u);
    EXPECT_EQ(f75.cycles[0].halfedges, (std::vector<Halfedge>{{1, true}}));
    EXPECT_EQ(f75.cycles[1].halfedges, (std::vector<Halfedge>{{69, true}}));

    // Key closed edge 1 at 47: its first sample, width 3, and the repeated end sample.
    const KeyEdge& e1 = l.keyEdges[idx.find(1)->index];
    EXPECT_TRUE(e1.closed);
    EXPECT_EQ(e1.time, 47.0);
    ASSERT_GT(e1.curve.size(), 2u);
    EXPECT_TRUE(e1.curve.front() == (Sample{374.316, 155.509, 3}));
    EXPECT_TRUE(e1.curve.back() == e1.curve.front());

    // Every open key edge ends exactly on its vertices.
    for (const KeyEdge& e : l.keyEdges) {
        if (e.closed) continue;
        const KeyVertex& a = l.keyVertices[idx.find(e.start)->index];
        const KeyVertex& b = l.keyVertices[idx.find(e.end)->index];
        EXPECT_TRUE((Vec2{e.curve.front().x, e.curve.front().y}) == a.position) << "edge " << e.id;
        EXPECT_TRUE((Vec2{e.curve.back().x, e.curve.back().y}) == b.position) << "edge " << e.id;
        EXPECT_EQ(e.time, a.time);
    }
    // Open inbetween edges: paths and animated vertices as written.
    for (const InbetweenEdge& e : l.inbetweenEdges)
        if (!e.closed) {
            EXPECT_FALSE(e.start.vertices.empty());
            EXPECT_FALSE(e.end.vertices.empty());
        }
}

// The n0 convention: walking both ways from the first listed node finds, at every quarter
// frame, a node alive at that time, and so does VPaint 1.6/1.7's earliest-root walk.
TEST(VpaintImport, TorusBothRootConventions) {
    VAC_REQUIRE_TORUS();
    test::VecParsed p = importValid(test::torusPath("1.6"));
    const Layer& l = p.result.document.layers[0];
    // The torus hole's first listed node has a `before`: the conventions really differ.
    EXPECT_NE(l.inbetweenFaces[0].cycles[1].nodes[0].before, kNullLabel);
    expectBothConventionsWork(l, l.inbetweenFaces[0]);
}

TEST(VpaintImport, RenumberedNodesFirstNodeNotEarliest) {
    test::VecParsed p = importValid(test::sourcePath("conformance/vpaint/valid/renumbered-nodes.vec"));
    const Layer& l = p.result.document.layers[0];
    ASSERT_EQ(l.inbetweenFaces.size(), 1u);
    const AnimatedCycle& c = l.inbetweenFaces[0].cycles[0];
    EXPECT_EQ(c.nodes[0].label, 9u);  // the listed order is kept
    EXPECT_EQ(c.nodes[0].before, 4u);
    expectBothConventionsWork(l, l.inbetweenFaces[0]);
}

TEST(VpaintImport, SeveralBeforeAndAfterFaces) {
    test::VecParsed p = importValid(test::sourcePath("conformance/vpaint/valid/several-before-after-faces.vec"));
    const Layer& l = p.result.document.layers[0];
    const InbetweenFace& f = l.inbetweenFaces[0];
    EXPECT_EQ(f.beforeFaces, (std::vector<Id>{3, 4}));
    EXPECT_EQ(f.afterFaces, (std::vector<Id>{7, 8}));
    IdIndex idx(l);
    // cycleoffset is the after cycle's starting point; the before cycle's is 0.
    const InbetweenEdge& e = l.inbetweenEdges[idx.find(10)->index];
    EXPECT_EQ(e.afterCycle.s0, 0.25);
    EXPECT_EQ(e.beforeCycle.s0, 0.0);
    expectBothConventionsWork(l, f);
}

TEST(VpaintImport, KeyCellsOutsidePlaybackRange) {
    test::VecParsed p = importValid(test::sourcePath("conformance/vpaint/valid/keys-outside-range.vec"));
    const Document& d = p.result.document;
    EXPECT_EQ(d.playback->end, 10.0);
    EXPECT_EQ(keyTimes(d.layers[0]), (std::vector<double>{-5, 100}));
}

TEST(VpaintImport, SeveralLayers17) {
    test::VecParsed p = importValid(test::sourcePath("conformance/vpaint/valid/several-layers.vec"));
    const Document& d = p.result.document;
    ASSERT_EQ(d.layers.size(), 2u);
    EXPECT_EQ(p.info.layers, 2u);
    EXPECT_EQ(d.layers[0].name, "Back");
    EXPECT_TRUE(d.layers[0].visible);
    EXPECT_TRUE(d.layers[0].background.has_value());
    EXPECT_EQ(d.layers[1].name, "Front");
    EXPECT_FALSE(d.layers[1].visible);
    EXPECT_FALSE(d.layers[1].background.has_value());
    // Each layer has its own id space: id 3 is an open edge in one, a closed edge in the other.
    EXPECT_FALSE(d.layers[0].keyEdges[0].closed);
    EXPECT_TRUE(d.layers[1].keyEdges[0].closed);
    EXPECT_EQ(d.layers[1].keyFaces[0].color.a, 0.5);
    EXPECT_FALSE(test::hasCode(p.diags, Code::VecVersionLimit));
}

TEST(VpaintImport, SeveralLayersIn16FileAreReadAndReported) {
    std::string text = test::readText(test::sourcePath("conformance/vpaint/valid/several-layers.vec"));
    text.replace(text.find("version=\"1.7\""), 13, "version=\"1.6\"");
    test::VecParsed p = test::importVecText(text);
    ASSERT_TRUE(p.result.ok());
    EXPECT_EQ(p.result.document.layers.size(), 2u);
    EXPECT_TRUE(test::hasCode(p.diags, Code::VecVersionLimit)) << test::dump(p.diags);
}

TEST(VpaintImport, Format10SmallFile) {
    test::VecParsed p = importValid(test::sourcePath("conformance/vpaint/valid/format-1.0.vec"));
    const Document& d = p.result.document;
    EXPECT_TRUE(p.info.format10);
    EXPECT_EQ(d.playback->end, 10.0);
    EXPECT_EQ(d.playback->mode, PlayMode::Loop);
    EXPECT_EQ(d.canvas->width, 100.0);
    const Layer& l = d.layers[0];
    ASSERT_TRUE(l.background);
    EXPECT_TRUE(l.background->color == (Color{255, 255, 255, 1}));
    EXPECT_TRUE(l.keyVertices[0].position == (Vec2{10, 10}));
    EXPECT_TRUE(l.keyVertices[0].color == (Color{0, 0, 255, 1}));  // kept, though VPaint resets it
    EXPECT_TRUE(l.keyEdges[0].color == (Color{255, 0, 0, 0.5}));
    EXPECT_EQ(l.keyEdges[0].curve.size(), 3u);
    EXPECT_EQ(l.keyFaces[0].cycles[0].halfedges, (std::vector<Halfedge>{{3, true}, {3, false}}));
    EXPECT_EQ(p.diags.count(Severity::Warning), 0u) << test::dump(p.diags);
}

TEST(VpaintImport, TolerantTokenisers) {
    test::VecParsed p = importValid(test::sourcePath("conformance/vpaint/valid/tolerant-syntax.vec"));
    const Layer& l = p.result.document.layers[0];
    IdIndex idx(l);
    EXPECT_EQ(l.keyEdges[idx.find(3)->index].curve.size(), 3u);
    EXPECT_TRUE(l.keyEdges[idx.find(7)->index].curve[1] == (Sample{15, 50, 2}));
    EXPECT_EQ(l.keyFaces[0].cycles[0].halfedges.size(), 2u);
    const InbetweenEdge& e = l.inbetweenEdges[0];
    EXPECT_EQ(e.beforePath.halfedges, (std::vector<Halfedge>{{3, true}}));
    EXPECT_EQ(e.end.vertices, std::vector<Id>{9});
}

// Every invalid conformance file reports its expected code on the expected line
// (<!-- expect CODE LINE -->), and nothing crashes.
TEST(VpaintImport, InvalidConformanceFiles) {
    auto files = test::filesIn("conformance/vpaint/invalid", ".vec");
    ASSERT_GE(files.size(), 15u);
    std::regex expect("<!-- expect ([A-Z_]+) ([0-9]+) -->");
    for (const std::string& f : files) {
        std::string text = test::readText(f);
        std::smatch m;
        ASSERT_TRUE(std::regex_search(text, m, expect)) << f << " has no expect comment";
        std::optional<Code> code = findCode(m[1].str());
        ASSERT_TRUE(code) << f << ": unknown code " << m[1];
        auto line = static_cast<std::uint32_t>(std::stoul(m[2].str()));
        Diagnostics d;
        ReadResult r = readDocument(std::vector<char>(text.begin(), text.end()), ReadOptions{}, d);
        if (r.ok()) validate(r.document, ValidateOptions{}, d, &r.sourceMap);
        bool found = false;
        for (const Diagnostic& x : d.items()) found |= x.code == *code && x.location.line == line;
        EXPECT_TRUE(found) << f << ": expected " << m[1] << " on line " << line << "\n" << test::dump(d);
        EXPECT_TRUE(d.hasErrors()) << f;
    }
}

TEST(VpaintImport, VersionHandling) {
    auto doc = [](const std::string& version) {
        return "<vec" + version + "><playback/><canvas/><layer><objects/></layer></vec>";
    };
    test::VecParsed newer = test::importVecText(doc(" version=\"1.9\""));
    EXPECT_TRUE(newer.result.ok());
    EXPECT_TRUE(test::hasCode(newer.diags, Code::VecNewerVersion));
    test::VecParsed none = test::importVecText(doc(""));
    EXPECT_TRUE(none.result.ok());
    EXPECT_TRUE(test::hasCode(none.diags, Code::VecBadVersion));
    test::VecParsed major = test::importVecText(doc(" version=\"2.0\""));
    EXPECT_EQ(major.result.status, ReadStatus::UnsupportedVersion);
    test::VecParsed patch = test::importVecText(doc(" version=\"1.7.2\""));
    EXPECT_EQ(patch.info.minor, 7u);
    EXPECT_FALSE(test::hasCode(patch.diags, Code::VecBadVersion));
    test::VecParsed notVec = test::importVecText("<vac version=\"1.0\"/>");
    EXPECT_EQ(notVec.result.status, ReadStatus::NotVac);
}

TEST(VpaintImport, DefaultsAndVPaintReadings) {
    // Missing playback/canvas: VPaint's defaults, reported. Missing frame: frame 0.
    test::VecParsed p = test::importVecText(
        "<vec version=\"1.6\"><layer><objects><vertex id=\"0\" position=\"1 2\"/></objects></layer></vec>");
    ASSERT_TRUE(p.result.ok());
    EXPECT_TRUE(test::hasCode(p.diags, Code::VecMissingElement));
    EXPECT_EQ(p.result.document.playback->end, 47.0);
    EXPECT_EQ(p.result.document.playback->fps, 24.0);
    EXPECT_EQ(p.result.document.canvas->width, 1280.0);
    EXPECT_EQ(p.result.document.layers[0].keyVertices[0].time, 0.0);
    EXPECT_EQ(p.result.document.layers[0].keyVertices[0].id, 0u);
}

TEST(VpaintImport, CurveWarpAndClosing) {
    // An open edge whose curve misses its vertices is warped onto them (reference 3.2); a
    // closed curve that does not repeat its first sample gets it repeated.
    test::VecParsed p = test::importVecText(
        "<vec version=\"1.6\"><playback/><canvas/><layer><objects>"
        "<vertex id=\"1\" position=\"0 0\"/><vertex id=\"2\" position=\"10 0\"/>"
        "<edge id=\"3\" startvertex=\"1\" endvertex=\"2\" curve=\"xywdense(5 1,1,2 5,1,2 9,1,2)\"/>"
        "<edge id=\"4\" curve=\"xywdense(5 0,0,1 4,0,1 4,4,1 0,4,1)\"/>"
        "<edge id=\"5\" curve=\"xywdense(7 0,0,1 4,0,1 0,0,1 1)\"/>"
        "</objects></layer></vec>");
    ASSERT_TRUE(p.result.ok());
    const Layer& l = p.result.document.layers[0];
    const auto& c = l.keyEdges[0].curve;
    EXPECT_TRUE(c[0] == (Sample{0, 0, 2}));
    EXPECT_TRUE(c[1] == (Sample{5, 0, 2}));  // half-way: shifted by the mean of both shifts
    EXPECT_TRUE(c[2] == (Sample{10, 0, 2}));
    EXPECT_TRUE(test::hasCode(p.diags, Code::VecCurveWarped));
    EXPECT_EQ(l.keyEdges[1].curve.size(), 5u);
    EXPECT_TRUE(test::hasCode(p.diags, Code::VecCurveNotClosed));
    EXPECT_TRUE(test::hasCode(p.diags, Code::VecSamplingStep));
    EXPECT_TRUE(test::hasCode(p.diags, Code::VecIgnoredText));  // the left-over "1"
}

TEST(VpaintImport, NodeSignsResolvedByCellKind) {
    test::VecParsed p = test::importVecText(
        "<vec version=\"1.7\"><playback/><canvas/><layer><objects>"
        "<inbetweenface id=\"9\" cycles=\"[1:(3,1,1,_,_)] [1:(4+,1,1,_,_)]\" beforefaces=\"\" afterfaces=\"\"/>"
        "<edge id=\"3\" curve=\"xywdense(5 0,0,1 4,0,1 0,0,1)\"/><vertex id=\"4\" position=\"0 0\"/>"
        "</objects></layer></vec>");
    ASSERT_TRUE(p.result.ok());
    const InbetweenFace& f = p.result.document.layers[0].inbetweenFaces[0];
    EXPECT_EQ(f.cycles[0].nodes[0].orientation, Orientation::Forward);  // edge without sign: '+'
    EXPECT_EQ(f.cycles[1].nodes[0].orientation, Orientation::None);     // vertex with sign: ignored
    EXPECT_TRUE(test::hasCode(p.diags, Code::VecNodeSign));
    EXPECT_FALSE(test::hasCode(p.diags, Code::VecVersionLimit));  // empty face lists are fine in 1.7
}

TEST(VpaintImport, UnknownContentKeptAndReported) {
    test::VecParsed p = test::importVecText(
        "<vec version=\"1.6\" x=\"1\"><playback/><canvas/><future/><layer><objects>"
        "<vertex id=\"1\" position=\"0 0\" weight=\"3\"><note>hi</note></vertex>"
        "</objects></layer></vec>");
    ASSERT_TRUE(p.result.ok());
    const Document& d = p.result.document;
    EXPECT_EQ(d.extras.attributes.size(), 1u);
    EXPECT_EQ(d.extras.elements, std::vector<std::string>{"<future/>"});
    const KeyVertex& v = d.layers[0].keyVertices[0];
    ASSERT_EQ(v.extras.attributes.size(), 1u);
    EXPECT_EQ(v.extras.attributes[0].value, "3");
    EXPECT_EQ(v.extras.elements.size(), 1u);
    EXPECT_TRUE(test::hasCode(p.diags, Code::UnknownAttribute));
    EXPECT_TRUE(test::hasCode(p.diags, Code::UnknownElement));
}

TEST(VpaintImport, RepeatedObjectsKeepOnlyTheLast) {
    test::VecParsed p = test::importVecText(
        "<vec version=\"1.6\"><playback/><canvas/><layer>"
        "<objects><vertex id=\"1\" position=\"0 0\"/></objects>"
        "<objects><vertex id=\"2\" position=\"0 0\"/></objects></layer></vec>");
    ASSERT_TRUE(p.result.ok());
    const Layer& l = p.result.document.layers[0];
    ASSERT_EQ(l.cellCount(), 1u);
    EXPECT_EQ(l.keyVertices[0].id, 2u);
    EXPECT_EQ(p.result.sourceMap.layers[0].cells[vac::CellKind::KeyVertex].size(), 1u);
    EXPECT_TRUE(test::hasCode(p.diags, Code::VecRepeatedElement));
}

TEST(VpaintImport, ValidatorDiagnosticsPointIntoTheVec) {
    std::string path = test::sourcePath("conformance/vpaint/invalid/unresolved-start-vertex.vec");
    Diagnostics d;
    ReadResult r = readDocumentFile(path, ReadOptions{}, d);
    ASSERT_TRUE(r.ok());
    validate(r.document, ValidateOptions{}, d, &r.sourceMap);
    bool found = false;
    for (const Diagnostic& x : d.items())
        if (x.code == Code::UnresolvedReference) {
            found = true;
            EXPECT_EQ(x.location.line, 10u);
            EXPECT_EQ(x.location.column, 7u);
        }
    EXPECT_TRUE(found) << test::dump(d);
}

TEST(VpaintImport, LimitsAreChecked) {
    ReadOptions o;
    o.limits.maxSamplesPerCurve = 2;
    Diagnostics d;
    std::string text =
        "<vec version=\"1.6\"><layer><objects><edge id=\"4\" curve=\"xywdense(5 0,0,1 4,0,1 0,0,1)\"/>"
        "</objects></layer></vec>";
    ReadResult r = readVec(std::vector<char>(text.begin(), text.end()), o, d);
    EXPECT_FALSE(r.ok());
    EXPECT_TRUE(test::hasCode(d, Code::LimitSamples));
}

// Garbage, truncations and byte flips of the torus never crash (run under ASan in CI).
TEST(VpaintImport, MutatedTorusNeverCrashes) {
    VAC_REQUIRE_TORUS();
    std::string text = test::readText(test::torusPath("1.6"));
    ASSERT_FALSE(text.empty());
    std::uint64_t state = 88172645463325252ull;
    auto next = [&] {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        return state;
    };
    const char pool[] = "[]():,+-_ 0123456789.e\"<>/x";
    int withErrors = 0;
    for (int i = 0; i < 300; ++i) {
        std::string m = text;
        for (int k = 0; k < 4; ++k) m[next() % m.size()] = pool[next() % (sizeof pool - 1)];
        if (i % 10 == 0) m.resize(next() % m.size());
        Diagnostics d;
        ReadResult r = readVec(std::vector<char>(m.begin(), m.end()), ReadOptions{}, d);
        if (r.ok()) validate(r.document, ValidateOptions{}, d, &r.sourceMap);
        withErrors += d.hasErrors();
    }
    EXPECT_GT(withErrors, 100);
}

// As VPaint 1.6 re-saves: labels renumbered and the nodes listed in another order, so that
// the first listed node is in the middle of the time chain. The import keeps that order,
// validates, and both root conventions still find a live node at every quarter frame.
TEST(VpaintImport, TorusWithRenumberedAndReorderedNodes) {
    VAC_REQUIRE_TORUS();
    test::VecParsed p = importValid(test::torusPath("1.6"));
    Document doc = p.result.document;
    for (InbetweenFace& f : doc.layers[0].inbetweenFaces)
        for (AnimatedCycle& c : f.cycles) {
            auto relabel = [](NodeLabel l) { return l == kNullLabel ? l : 1000 - 7 * l; };
            for (AnimatedCycleNode& n : c.nodes) {
                n.label = relabel(n.label);
                n.previous = relabel(n.previous);
                n.next = relabel(n.next);
                n.before = relabel(n.before);
                n.after = relabel(n.after);
            }
            std::rotate(c.nodes.begin(), c.nodes.begin() + static_cast<long>(c.nodes.size() / 2), c.nodes.end());
        }
    std::string vec, error;
    ASSERT_TRUE(writeVec(doc, WriteOptions{}, vec).ok());
    test::VecParsed q = test::importVecText(vec);
    ASSERT_TRUE(q.result.ok());
    validate(q.result.document, ValidateOptions{}, q.diags, &q.result.sourceMap);
    EXPECT_FALSE(q.diags.hasErrors()) << test::dump(q.diags);
    EXPECT_TRUE(q.result.document == doc);
    const Layer& l = q.result.document.layers[0];
    EXPECT_EQ(l.inbetweenFaces[0].cycles[1].nodes[0].label, doc.layers[0].inbetweenFaces[0].cycles[1].nodes[0].label);
    expectBothConventionsWork(l, l.inbetweenFaces[0]);
}

// A .vec value that a .vac may not hold gets the .vac reader's code (A.2.3), so the import is
// not cleaner than the .vac it writes (fuzz: a negative canvas size imported without error,
// and its .vac then failed to read back).
TEST(VpaintImport, NegativeCanvasSizeAndFpsAreBadValues) {
    const char* const ok = "<canvas position=\"0 0\" size=\"100 100\"/>";
    const std::pair<const char*, const char*> cases[] = {{"24", "<canvas position=\"0 0\" size=\"100 -100\"/>"},
                                                         {"24", "<canvas position=\"0 0\" size=\"-1 100\"/>"},
                                                         {"-24", ok},
                                                         {"0", ok}};
    for (const auto& [fps, canvas] : cases) {
        std::string text = std::string("<?xml version=\"1.0\"?>\n<vec version=\"1.6\">\n") +
                           "<playback framerange=\"0 10\" fps=\"" + fps +
                           "\" subframeinbetweening=\"off\" playmode=\"normal\"/>\n" + canvas +
                           "\n<layer><objects/></layer>\n</vec>\n";
        auto p = vac::test::importVecText(text);
        EXPECT_TRUE(vac::test::hasCode(p.diags, vac::Code::BadValue)) << canvas << vac::test::dump(p.diags);
    }
}
