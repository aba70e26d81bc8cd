// SPDX-License-Identifier: MIT
// The time slice (spec/evaluation.md 6.12, 6.13, 6.16): the slice of every valid
// conformance file validates at many times, keeps ids, and matches the golden slices.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "slice_times.hpp"
#include "test_util.hpp"
#include "vpaint_util.hpp"
#include "vac/gen.hpp"
#include "vac/io.hpp"
#include "vac/slice.hpp"
#include "vac/validate.hpp"

namespace vac {
namespace {

Document load(const std::string& path) {
    Diagnostics d(DiagnosticsOptions{});
    ReadResult r = readDocumentFile(path, ReadOptions{}, d);
    EXPECT_TRUE(r.ok()) << path << "\n" << test::dump(d);
    return std::move(r.document);
}

Document loadValid(const std::string& name) { return load(test::sourcePath("conformance/valid/" + name)); }

std::string stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

// 6.12: key cells only, all at t, ids of source cells, same relative depth order.
void expectWellFormedSlice(const Document& src, const SliceResult& s, double t, const std::string& what) {
    ASSERT_EQ(s.document.layers.size(), src.layers.size()) << what;
    for (std::size_t li = 0; li < src.layers.size(); ++li) {
        const Layer& l = s.document.layers[li];
        const Layer& from = src.layers[li];
        EXPECT_TRUE(l.inbetweenVertices.empty() && l.inbetweenEdges.empty() && l.inbetweenFaces.empty()) << what;
        for (const auto& v : l.keyVertices) EXPECT_EQ(v.time, t) << what;
        for (const auto& e : l.keyEdges) EXPECT_EQ(e.time, t) << what;
        for (const auto& f : l.keyFaces) EXPECT_EQ(f.time, t) << what;
        ASSERT_EQ(s.sources[li].size(), l.order.size()) << what;
        IdIndex index(from);
        Evaluator ev(from);
        std::uint32_t lastDepth = 0;
        for (std::size_t k = 0; k < l.order.size(); ++k) {
            CellRef src = s.sources[li][k];
            EXPECT_EQ(l.idOf(l.order[k]), from.idOf(src)) << what;
            EXPECT_TRUE(ev.existsAt(src, t)) << what;
            auto depth = std::find(from.order.begin(), from.order.end(), src) - from.order.begin();
            if (k > 0) EXPECT_GT(static_cast<std::uint32_t>(depth), lastDepth) << what;
            lastDepth = static_cast<std::uint32_t>(depth);
        }
        EXPECT_EQ(l.order.size(), cellsAt(from, index, t).size()) << what << ": every alive cell is sliced";
    }
}

TEST(Slice, EveryValidFileSlicesToAValidVacAtManyTimes) {
    auto files = test::filesIn("conformance/valid", ".vac");
    ASSERT_GE(files.size(), 10u);
    std::size_t slices = 0;
    for (const std::string& f : files) {
        Document doc = load(f);
        DocumentEvaluator ev(doc);
        for (double t : test::manyTimes(doc, 32)) {
            SliceResult s = ev.slice(t);
            std::string what = stem(f) + " at t=" + std::to_string(t);
            EXPECT_TRUE(s.ok()) << what << ": " << (s.skipped.empty() ? "" : evalErrorName(s.skipped[0].error));
            expectWellFormedSlice(doc, s, t, what);
            Diagnostics d(DiagnosticsOptions{});
            ValidateSummary v = validate(s.document, ValidateOptions{}, d);
            EXPECT_EQ(v.errors, 0u) << what << "\n" << test::dump(d);
            ++slices;
        }
    }
    EXPECT_GT(slices, 200u);
}

// Generated animations (vac-gen) with every topological event, both presets.
TEST(Slice, GeneratedAnimationsSliceToValidVacs) {
    for (GenPreset preset : {GenPreset::Long, GenPreset::Huge}) {
        GenOptions o;
        o.strokes = 12;
        o.faces = 6;
        o.events = 12;
        o.keys = 4;
        o.preset = preset;
        GenResult gen = generateDocument(o);
        const GenStats& stats = gen.stats;
        const Document& doc = gen.document;
        EXPECT_EQ(stats.placedEvents(), 12u);
        DocumentEvaluator ev(doc);
        for (double t : test::manyTimes(doc, 40)) {
            SliceResult s = ev.slice(t);
            std::string what = std::string(genPresetName(preset)) + " at t=" + std::to_string(t);
            EXPECT_TRUE(s.ok()) << what;
            expectWellFormedSlice(doc, s, t, what);
            Diagnostics d(DiagnosticsOptions{});
            EXPECT_EQ(validate(s.document, ValidateOptions{}, d).errors, 0u) << what << "\n" << test::dump(d);
        }
    }
}

TEST(Slice, RoundTripsThroughXml) {
    Document doc = loadValid("eval-face-morph.vac");
    SliceResult s = slice(doc, 3.5);
    std::string bytes, error;
    ASSERT_TRUE(encodeDocument(s.document, WriteOptions{}, bytes).ok());
    Diagnostics d(DiagnosticsOptions{});
    ReadResult back = readDocument(std::vector<char>(bytes.begin(), bytes.end()), ReadOptions{}, d);
    ASSERT_TRUE(back.ok());
    EXPECT_TRUE(back.document == s.document);
}

// 6.13: at a key time only the key cells at that time and the inbetween cells across it.
TEST(Slice, EdgeGrowingFromAVertex) {
    Document doc = loadValid("event-edge-grow.vac");
    Layer at0 = slice(doc, 0).document.layers[0];
    ASSERT_EQ(at0.order.size(), 1u);
    EXPECT_EQ(at0.keyVertices[0].id, 1u);
    Layer after = slice(doc, test::kJustAway).document.layers[0];
    ASSERT_EQ(after.keyEdges.size(), 1u);
    const KeyEdge& e = after.keyEdges[0];
    EXPECT_EQ(e.id, 7u);
    EXPECT_EQ(e.start, 5u);
    EXPECT_EQ(e.end, 6u);
    // A growing edge keeps the after path's widths (6.8.4) and starts almost as a point.
    for (const Sample& q : e.curve) EXPECT_EQ(q.width, 4.0);
    EXPECT_LT(std::hypot(e.curve.front().x - e.curve.back().x, e.curve.front().y - e.curve.back().y), 1.0);
    Layer before10 = slice(doc, 10 - test::kJustAway).document.layers[0];
    ASSERT_EQ(before10.keyEdges.size(), 1u);
    EXPECT_NEAR(before10.keyEdges[0].curve.front().x, 100.0, 10.0 / 64 + 1e-3);  // speed 10 at t=10
    Layer at10 = slice(doc, 10).document.layers[0];
    ASSERT_EQ(at10.keyEdges.size(), 1u);
    EXPECT_EQ(at10.keyEdges[0].id, 4u);
    EXPECT_EQ(at10.keyVertices.size(), 2u);
}

TEST(Slice, EdgeCutByAnAppearingVertex) {
    Document doc = loadValid("event-edge-cut.vac");
    auto ids = [](const Layer& l) {
        std::vector<Id> v;
        for (CellRef r : l.order) v.push_back(l.idOf(r));
        std::sort(v.begin(), v.end());
        return v;
    };
    EXPECT_EQ(ids(slice(doc, 10 - test::kJustAway).document.layers[0]), (std::vector<Id>{14, 15, 19}));
    EXPECT_EQ(ids(slice(doc, 10).document.layers[0]), (std::vector<Id>{4, 5, 6, 7, 8}));
    Layer after = slice(doc, 10 + test::kJustAway).document.layers[0];
    EXPECT_EQ(ids(after), (std::vector<Id>{16, 17, 18, 20, 21}));
    // The two halves share the moving vertex 17.
    for (const KeyEdge& e : after.keyEdges) EXPECT_TRUE(e.start == 17 || e.end == 17);
}

TEST(Slice, HoleAppearsAndClosedEdgeShrinks) {
    Document hole = loadValid("event-hole-appear.vac");
    Layer l = slice(hole, 5).document.layers[0];
    ASSERT_EQ(l.keyFaces.size(), 1u);
    ASSERT_EQ(l.keyFaces[0].cycles.size(), 2u);
    EXPECT_EQ(l.keyFaces[0].cycles[1].halfedges.size(), 1u);
    EXPECT_EQ(l.keyFaces[0].cycles[1].halfedges[0].edge, 8u);
    Document shrink = loadValid("event-closed-edge-shrink.vac");
    Layer s = slice(shrink, 10 - test::kJustAway).document.layers[0];
    ASSERT_EQ(s.keyEdges.size(), 1u);
    ASSERT_TRUE(s.keyEdges[0].closed);
    for (const Sample& q : s.keyEdges[0].curve) {
        EXPECT_NEAR(q.x, 230, 0.2);  // (30 + 80) / 640 away at most
        EXPECT_EQ(q.width, 3.0);     // a shrinking edge keeps the before cycle's widths
    }
    Layer at10 = slice(shrink, 10).document.layers[0];
    ASSERT_EQ(at10.keyFaces.size(), 1u);
    EXPECT_TRUE(at10.keyFaces[0].cycles[0].isVertex());
}

TEST(Slice, VertexSplitAndMerge) {
    Document split = loadValid("event-vertex-split.vac");
    Layer l = slice(split, 5).document.layers[0];
    EXPECT_EQ(l.keyVertices.size(), 3u);  // 9, 10, 11
    EXPECT_EQ(l.keyEdges.size(), 2u);
    Layer l0 = slice(split, test::kJustAway).document.layers[0];
    // Just after the split the two ends are almost where vertex 2 was.
    for (const KeyVertex& v : l0.keyVertices)
        if (v.id != 9) EXPECT_LT(std::hypot(v.position.x - 200, v.position.y - 150), 2.0);
    Document merge = loadValid("event-vertex-merge.vac");
    Layer m = slice(merge, 10 - test::kJustAway).document.layers[0];
    for (const KeyVertex& v : m.keyVertices)
        if (v.id != 9) EXPECT_LT(std::hypot(v.position.x - 200, v.position.y - 150), 2.0);
}

// VPaint's torus (appendix A): every frame slices to a valid VAC, and the hole's cycle
// changes kind as the reference describes (a slit, a tree-like slit at 7, a non-simple cycle,
// two halfedges at 23, one closed edge after).
TEST(Slice, TorusFramesValidateAndTheHoleChangesKind) {
    VAC_REQUIRE_TORUS();
    Document doc = load(test::torusPath("1.6"));
    DocumentEvaluator ev(doc);
    for (int f = 0; f <= 47; ++f) {
        for (double t : {static_cast<double>(f), f + 0.5}) {
            SliceResult s = ev.slice(t);
            EXPECT_TRUE(s.ok()) << t;
            Diagnostics d(DiagnosticsOptions{});
            EXPECT_EQ(validate(s.document, ValidateOptions{}, d).errors, 0u) << t << "\n" << test::dump(d);
        }
    }
    auto hole = [&](double t) {
        std::string text;
        SliceResult s = ev.slice(t);
        for (const KeyFace& f : s.document.layers[0].keyFaces)
            if (f.id == 76 && f.cycles.size() == 2)
                for (const Halfedge& h : f.cycles[1].halfedges)
                    text += std::to_string(h.edge) + (h.forward ? "+ " : "- ");
        return text;
    };
    EXPECT_EQ(hole(3), "13+ 13- ");
    EXPECT_EQ(hole(7), "15- 15+ 16+ 16- ");
    EXPECT_EQ(hole(15), "55- 58- 58+ 56+ 60+ 60- ");
    EXPECT_EQ(hole(23), "52- 51- ");
    EXPECT_EQ(hole(30), "70- ");
}

// 6.16: the golden slices. Regenerate with VAC_UPDATE_GOLDEN=1 (then review the diff).
TEST(Slice, MatchesGoldenSlices) {
    bool update = std::getenv("VAC_UPDATE_GOLDEN") != nullptr;
    std::size_t compared = 0;
    for (const std::string& f : test::filesIn("conformance/valid", ".vac")) {
        std::string dir = test::sourcePath("conformance/slices/" + stem(f));
        if (!update && !std::filesystem::exists(dir)) continue;  // a file added without goldens
        Document doc = load(f);
        DocumentEvaluator ev(doc);
        if (update) std::filesystem::create_directories(dir);
        for (double t : test::goldenTimes(doc)) {
            std::string path = dir + "/" + test::timeName(t) + ".txt";
            std::string text = vac::test::sliceTextOf(ev.slice(t).document, t);
            if (update) {
                std::ofstream(path, std::ios::binary) << text;
                continue;
            }
            ASSERT_TRUE(std::filesystem::exists(path)) << "missing golden " << path;
            std::string why;
            EXPECT_TRUE(sameSliceText(test::readText(path), text, why)) << path << ": " << why;
            ++compared;
        }
    }
    if (!update) EXPECT_GE(compared, 60u);
}

TEST(Slice, TextComparisonToleratesOnlySmallNumericDifferences) {
    std::string why;
    EXPECT_TRUE(sameSliceText("key-vertex 1 10 20\n", "key-vertex 1 10.0000001 20\n", why));
    EXPECT_FALSE(sameSliceText("key-vertex 1 10 20\n", "key-vertex 1 10.001 20\n", why));
    EXPECT_FALSE(sameSliceText("key-vertex 1 10 20\n", "key-vertex 2 10 20\n", why));
    EXPECT_FALSE(sameSliceText("key-vertex 1 10 20\n", "key-vertex 1 10 20\nkey-vertex 2 0 0\n", why));
    EXPECT_NE(why.find("line 2"), std::string::npos);
}

}  // namespace
}  // namespace vac
