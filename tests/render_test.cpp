// SPDX-License-Identifier: MIT
// Drawables at a time (include/vac/render.hpp, spec/evaluation.md 6.19).
#include <gtest/gtest.h>

#include <cmath>

#include "test_util.hpp"
#include "vac/builder.hpp"
#include "vac/render.hpp"
#include "vac/slice.hpp"

namespace vac {
namespace {

Document load(const std::string& path) {
    test::Parsed p = test::parseXml(test::readText(path));
    EXPECT_TRUE(p.result.ok()) << path;
    return std::move(p.result.document);
}

// A straight stroke from (0, 0) to (10, 0), width 2.
Document segment() {
    Document doc;
    doc.layers.emplace_back();
    LayerBuilder b(doc.layers[0]);
    Id a = b.keyVertex(0, {0, 0}), c = b.keyVertex(0, {10, 0});
    b.keyOpenEdge(0, a, c, {{0, 0, 2}, {5, 0, 2}, {10, 0, 2}}, Color{255, 0, 0, 1});
    return doc;
}

double distanceToSegment(Vec2 p) {
    double x = std::clamp(p.x, 0.0, 10.0);
    return std::hypot(p.x - x, p.y);
}

TEST(Render, OpenStrokeOutlineHasBisectorJoinsAndRoundCaps) {
    Document doc = segment();
    RenderOptions o;
    o.capSegments = 0;
    Frame f = frameAt(doc, 0, o);
    ASSERT_EQ(f.drawables.size(), 1u);
    const Drawable& d = f.drawables[0];
    EXPECT_EQ(d.kind, DrawableKind::Stroke);
    EXPECT_EQ(d.type, CellType::KeyOpenEdge);
    EXPECT_EQ(d.color.r, 255);
    ASSERT_EQ(d.stroke.outline.size(), 1u);
    // Left side forward, right side back, no caps in the ring.
    const std::vector<Vec2>& ring = d.stroke.outline[0];
    ASSERT_EQ(ring.size(), 6u);
    EXPECT_EQ(ring[0].x, 0);
    EXPECT_EQ(ring[0].y, 1);
    EXPECT_EQ(ring[2].x, 10);
    EXPECT_EQ(ring[3].y, -1);
    ASSERT_EQ(d.stroke.caps.size(), 2u);
    EXPECT_EQ(d.stroke.caps[1].centre.x, 10);
    EXPECT_EQ(d.stroke.caps[1].radius, 1);

    o.capSegments = 4;
    f = frameAt(doc, 0, o);
    const std::vector<Vec2>& capped = f.drawables[0].stroke.outline[0];
    ASSERT_EQ(capped.size(), 6u + 2 * 3);
    std::size_t onCap = 0;
    for (const Vec2& p : capped) {
        EXPECT_NEAR(distanceToSegment(p), 1.0, 1e-12);
        if (p.x > 10 + 1e-9 || p.x < -1e-9) ++onCap;
    }
    EXPECT_EQ(onCap, 6u);                 // the half circles reach beyond the ends
    EXPECT_NEAR(capped[4].x, 11, 1e-12);  // the tip of the end cap, in the middle of its arc
}

TEST(Render, ClosedStrokeHasTwoRingsAndFacesKeepHolesAndWinding) {
    Document doc = load(test::sourcePath("conformance/valid/event-hole-appear.vac"));
    Frame f = frameAt(doc, 10);
    ASSERT_TRUE(f.ok());
    std::size_t faces = 0, strokes = 0;
    for (const Drawable& d : f.drawables) {
        if (d.kind == DrawableKind::Face) {
            ++faces;
            EXPECT_EQ(d.cell, 6u);
            EXPECT_EQ(d.face.rings.size(), 2u);  // outer boundary and hole
            EXPECT_EQ(d.face.winding, WindingRule::EvenOdd);
        } else {
            ++strokes;
            EXPECT_TRUE(d.stroke.closed);
            EXPECT_EQ(d.stroke.outline.size(), 2u);
            EXPECT_TRUE(d.stroke.caps.empty());
        }
    }
    EXPECT_EQ(faces, 1u);
    EXPECT_EQ(strokes, 2u);
    // At t = 0 the hole is a Steiner point: it encloses nothing and gives no ring.
    f = frameAt(doc, 0);
    for (const Drawable& d : f.drawables)
        if (d.kind == DrawableKind::Face) EXPECT_EQ(d.face.rings.size(), 1u);
}

TEST(Render, InbetweenCellsAreDrawnWithTheirSourceTypeInDepthOrder) {
    Document doc = load(test::sourcePath("conformance/valid/event-hole-appear.vac"));
    FrameBuilder frames(doc);
    Frame f;
    frames.frameAt(5, f);
    ASSERT_TRUE(f.ok());
    SliceResult s = slice(doc, 5);
    std::vector<Id> sliceIds;
    for (CellRef r : s.document.layers[0].order)
        if (r.kind != CellKind::KeyVertex) sliceIds.push_back(s.document.layers[0].idOf(r));
    std::vector<Id> ids;
    for (const Drawable& d : f.drawables) ids.push_back(d.cell);
    EXPECT_EQ(ids, sliceIds);
    ASSERT_EQ(f.drawables.size(), 3u);
    EXPECT_EQ(f.drawables[0].type, CellType::InbetweenFace);
    EXPECT_EQ(f.drawables[0].face.rings.size(), 2u);  // the hole is growing
    EXPECT_EQ(f.drawables[1].type, CellType::InbetweenClosedEdge);
    // The same frame again, reusing the storage, is the same.
    Frame g;
    frames.frameAt(5, g);
    frames.frameAt(5, f);
    ASSERT_EQ(f.drawables.size(), g.drawables.size());
    for (std::size_t k = 0; k < f.drawables.size(); ++k) {
        EXPECT_EQ(f.drawables[k].face.rings.size(), g.drawables[k].face.rings.size());
        EXPECT_EQ(f.drawables[k].stroke.outline.size(), g.drawables[k].stroke.outline.size());
    }
    EXPECT_EQ(frames.playbackTimes().size(), 11u);  // playback 0..10
}

TEST(Render, FacesInFrontOfTheirEdgesKeepTheirRings) {
    // Faces 4 and 5 come after their closed edges 1 and 2 in depth order.
    Document doc = load(test::sourcePath("conformance/valid/faces.vac"));
    for (double t : {0.0, 5.0}) {
        Frame f = frameAt(doc, t);
        std::size_t faces = 0;
        for (const Drawable& d : f.drawables)
            if (d.kind == DrawableKind::Face && d.cell != 27 && d.cell != 26) {
                ++faces;
                EXPECT_EQ(d.face.rings.size(), 1u) << "t=" << t << " face " << d.cell;
            }
        EXPECT_GE(faces, 2u);
    }
}

TEST(Render, SamplingStepAndLayersAndPlaybackWithoutSettings) {
    Document doc = load(test::sourcePath("conformance/valid/event-hole-appear.vac"));
    RenderOptions coarse;
    coarse.ds = 20;
    Frame fine = frameAt(doc, 5), rough = frameAt(doc, 5, coarse);
    EXPECT_LT(rough.drawables[1].stroke.centreLine.size(), fine.drawables[1].stroke.centreLine.size());
    doc.playback.reset();
    FrameBuilder frames(doc);
    std::vector<double> t = frames.playbackTimes();
    ASSERT_EQ(t.size(), 11u);
    EXPECT_EQ(t.front(), 0);
    EXPECT_EQ(t.back(), 10);
    Frame none;
    frames.layerFrameAt(7, 5, none);
    EXPECT_TRUE(none.drawables.empty());
    doc.layers[0].visible = false;
    EXPECT_TRUE(frameAt(doc, 5).drawables.empty());
}

TEST(Render, CellsThatCannotBeEvaluatedAreReportedNotDrawn) {
    Document doc = segment();
    LayerBuilder b(doc.layers[0]);
    b.inbetweenVertex(1, 999);  // unresolved after vertex
    Id k0 = b.keyVertex(0, {0, 0}), k1 = b.keyVertex(2, {0, 0});
    b.inbetweenOpenEdge(vertexPath(k0), vertexPath(k1), {{1234}}, {{1234}});
    Frame f = frameAt(doc, 1);
    EXPECT_FALSE(f.ok());
    EXPECT_TRUE(f.drawables.empty());
}

}  // namespace
}  // namespace vac
