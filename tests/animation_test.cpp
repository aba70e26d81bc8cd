// SPDX-License-Identifier: MIT
// The animation builder (include/vac/animation.hpp, spec/authoring.md chapter 13).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <random>

#include "vac/animation.hpp"
#include "vac/builder.hpp"
#include "vac/query.hpp"
#include "vac/slice.hpp"
#include "vac/validate.hpp"

namespace vac {
namespace {

std::size_t errorCount(const Layer& layer) {
    Document doc;
    doc.layers.push_back(layer);
    Diagnostics d(DiagnosticsOptions{});
    return validate(doc, ValidateOptions{}, d).errors;
}

std::string allErrors(const Layer& layer) {
    Document doc;
    doc.layers.push_back(layer);
    Diagnostics d(DiagnosticsOptions{});
    validate(doc, ValidateOptions{}, d);
    std::string s;
    for (const Diagnostic& x : d.items()) s += x.message + "\n";
    return s;
}

KeyStroke ring(const std::string& id, double cx, double cy, double r, int n = 12) {
    KeyStroke s;
    s.id = id;
    s.closed = true;
    for (int i = 0; i < n; ++i) {
        double a = 2 * 3.14159265358979323846 * i / n;
        s.points.push_back({cx + r * std::cos(a), cy + r * std::sin(a), 1.5});
    }
    return s;
}

KeyStroke line(const std::string& id, double x, double y, double len) {
    KeyStroke s;
    s.id = id;
    for (int i = 0; i <= 8; ++i) s.points.push_back({x + len * i / 8, y + 0.1 * i * i, 1 + 0.1 * i});
    return s;
}

KeyRegion region(const std::string& id, std::vector<std::string> boundary) {
    KeyRegion r;
    r.id = id;
    r.boundary = std::move(boundary);
    r.color = Color{200, 100, 50, 1};
    return r;
}

TEST(Animation, ContinuingStrokesAndRegionsGetInbetweenCells) {
    std::vector<KeyDrawing> keys(2);
    keys[0].time = 0;
    keys[0].strokes = {line("a", 0, 0, 50), ring("o", 100, 100, 40)};
    keys[0].regions = {region("r", {"o"})};
    keys[1].time = 10;
    keys[1].strokes = {line("a", 10, 5, 60), ring("o", 120, 100, 45)};
    keys[1].regions = {region("r", {"o"})};
    AnimationResult r = buildAnimation(keys);
    ASSERT_TRUE(r.ok()) << formatAnimationErrors(r.errors);
    const Layer& l = r.layer;
    EXPECT_EQ(l.keyEdges.size(), 4u);
    EXPECT_EQ(l.keyFaces.size(), 2u);
    EXPECT_EQ(l.inbetweenVertices.size(), 2u);
    EXPECT_EQ(l.inbetweenEdges.size(), 2u);
    ASSERT_EQ(l.inbetweenFaces.size(), 1u);
    EXPECT_EQ(l.inbetweenFaces[0].beforeFaces, std::vector<Id>{r.keyCells[0].at("r")});
    EXPECT_EQ(errorCount(l), 0u) << allErrors(l);
    // Default order: regions behind strokes, at every time.
    Document doc;
    doc.layers.push_back(l);
    Layer mid = slice(doc, 5).document.layers[0];
    std::vector<CellKind> kinds;
    for (CellRef c : mid.order)
        if (c.kind != CellKind::KeyVertex) kinds.push_back(c.kind);
    EXPECT_EQ(kinds, (std::vector<CellKind>{CellKind::KeyFace, CellKind::KeyEdge, CellKind::KeyEdge}));
}

TEST(Animation, EventsAppearDisappearHoleSplitMerge) {
    std::vector<KeyDrawing> keys(4);
    for (int k = 0; k < 4; ++k) keys[k].time = 6.0 * k;
    keys[0].strokes = {ring("o", 100, 100, 50), line("gone", 0, 0, 40)};
    keys[0].regions = {region("r", {"o"})};
    // a hole appears, an open stroke disappears, another appears
    keys[1].strokes = {ring("o", 100, 100, 50), ring("h", 100, 100, 10), line("new", 0, 50, 40)};
    keys[1].regions = {region("r", {"o", "h"})};
    // the hole disappears, the region splits in two
    keys[2].strokes = {ring("o1", 70, 100, 30), ring("o2", 140, 100, 30)};
    keys[2].strokes[0].from = keys[2].strokes[1].from = {"o"};
    keys[2].regions = {region("a", {"o1"}), region("b", {"o2"})};
    keys[2].regions[0].from = keys[2].regions[1].from = {"r"};
    keys[2].strokes.push_back(line("new", 0, 60, 40));
    // they merge again
    keys[3].strokes = {ring("mo", 100, 100, 60)};
    keys[3].strokes[0].from = {"o1", "o2"};
    keys[3].regions = {region("m", {"mo"})};
    keys[3].regions[0].from = {"a", "b"};
    AnimationResult r = buildAnimation(keys);
    ASSERT_TRUE(r.ok()) << formatAnimationErrors(r.errors);
    EXPECT_EQ(errorCount(r.layer), 0u) << allErrors(r.layer);
    Document doc;
    doc.layers.push_back(r.layer);
    DocumentEvaluator ev(doc);
    for (double t = 0; t <= 18; t += 0.5) EXPECT_TRUE(ev.slice(t).ok()) << t;
    // The hole grows from a point: at t = 0.5 the face has two cycles, one of them tiny.
    SliceResult s = ev.slice(0.5);
    bool found = false;
    for (const KeyFace& f : s.document.layers[0].keyFaces) found = found || f.cycles.size() == 2;
    EXPECT_TRUE(found);
    // Between the split keys two faces come from one key face.
    EXPECT_EQ(s.document.layers[0].keyFaces.size(), 1u);
    EXPECT_EQ(ev.slice(15).document.layers[0].keyFaces.size(), 2u);
}

TEST(Animation, InconsistentInputIsRejectedWithWhereAndWhy) {
    auto one = [](std::vector<KeyDrawing> keys) { return buildAnimation(keys); };
    std::vector<KeyDrawing> keys(2);
    keys[0].time = 0;
    keys[1].time = 1;
    keys[0].strokes = {line("a", 0, 0, 10)};
    keys[1].strokes = {ring("a", 0, 0, 10)};
    AnimationResult r = one(keys);
    ASSERT_EQ(r.errors.size(), 1u);
    EXPECT_EQ(r.errors[0].key, 1u);
    EXPECT_EQ(r.errors[0].id, "a");
    EXPECT_NE(r.errors[0].message.find("open"), std::string::npos);
    EXPECT_TRUE(r.layer.order.empty());

    keys[1].strokes = {line("b", 0, 0, 10)};
    keys[1].strokes[0].from = {"zz"};
    EXPECT_NE(formatAnimationErrors(one(keys).errors).find("key 1 (t=1) b: from 'zz'"), std::string::npos);

    keys[1].strokes[0].from.clear();
    keys[1].strokes[0].points[3].x = std::numeric_limits<double>::quiet_NaN();
    EXPECT_NE(formatAnimationErrors(one(keys).errors).find("point 3 is not finite"), std::string::npos);

    keys[1].strokes = {line("b", 0, 0, 10)};
    keys[1].regions = {region("r", {"b"})};
    EXPECT_NE(formatAnimationErrors(one(keys).errors).find("'b' is not a closed stroke"), std::string::npos);
    keys[1].regions = {region("r", {"nope"})};
    EXPECT_NE(formatAnimationErrors(one(keys).errors).find("not a stroke of this drawing"), std::string::npos);
    keys[1].regions = {region("b", {})};
    EXPECT_NE(formatAnimationErrors(one(keys).errors).find("id used twice"), std::string::npos);
    keys[1].regions.clear();
    keys[1].order = {"b", "b"};
    EXPECT_NE(formatAnimationErrors(one(keys).errors).find("order names an item twice"), std::string::npos);
    keys[1].order.clear();
    keys[1].time = 0;
    EXPECT_NE(formatAnimationErrors(one(keys).errors).find("increase strictly"), std::string::npos);
    keys[1].time = INFINITY;
    EXPECT_FALSE(one(keys).ok());
    keys[1].time = 1;
    keys[1].strokes[0].color.r = 300;
    EXPECT_NE(formatAnimationErrors(one(keys).errors).find("colour"), std::string::npos);

    // A region that continues another whose boundary goes elsewhere.
    std::vector<KeyDrawing> k2(2);
    k2[0].time = 0;
    k2[1].time = 1;
    k2[0].strokes = {ring("o", 0, 0, 10), ring("p", 50, 0, 10)};
    k2[0].regions = {region("r", {"o"})};
    k2[1].strokes = {ring("o", 0, 0, 10), ring("p", 50, 0, 10)};
    k2[1].regions = {region("r", {"p"})};
    r = one(k2);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(formatAnimationErrors(r.errors).find("neither continues"), std::string::npos);
}

// Random keyframed drawings: a few persistent open strokes and ringed regions (with holes
// now and then) that jitter, appear, disappear, split and merge.
std::vector<KeyDrawing> randomDrawings(std::mt19937& rng) {
    std::uniform_real_distribution<double> u(0, 1);
    auto chance = [&](double p) { return u(rng) < p; };
    int keyCount = 1 + static_cast<int>(rng() % 6);
    int next = 0;
    auto fresh = [&](const char* p) { return std::string(p) + std::to_string(next++); };
    struct Blob {
        std::string region, outer, hole;
        double x, y, r;
    };
    std::vector<std::string> lines;
    std::vector<Blob> blobs;
    std::vector<KeyDrawing> keys;
    double t = u(rng) * 10 - 5;
    for (int k = 0; k < keyCount; ++k) {
        KeyDrawing d;
        d.time = t;
        t += 0.25 + u(rng) * 8;
        std::vector<std::string> keptLines;
        for (const std::string& id : lines)
            if (chance(0.8)) keptLines.push_back(id);
        while (chance(0.5)) keptLines.push_back(fresh("l"));
        lines = keptLines;
        for (const std::string& id : lines) d.strokes.push_back(line(id, u(rng) * 300, u(rng) * 300, 10 + u(rng) * 90));
        std::vector<Blob> kept;
        std::vector<std::pair<std::vector<std::string>, std::vector<std::string>>> from;  // regions, strokes
        for (const Blob& b : blobs) {
            if (!chance(0.85)) continue;
            Blob c = b;
            c.x += u(rng) * 20 - 10;
            c.r = std::max(20.0, c.r + u(rng) * 10 - 5);
            if (!c.hole.empty() && chance(0.3)) c.hole.clear();
            else if (c.hole.empty() && chance(0.3)) c.hole = fresh("h");
            if (kept.size() < 6 && chance(0.15)) {  // split
                Blob a = c, s = c;
                a.region = fresh("r"), a.outer = fresh("o"), a.hole.clear();
                s.region = fresh("r"), s.outer = fresh("o"), s.hole.clear();
                s.x += 2.5 * c.r;
                kept.push_back(a);
                from.push_back({{b.region}, {b.outer}});
                kept.push_back(s);
                from.push_back({{b.region}, {b.outer}});
                continue;
            }
            kept.push_back(c);
            from.push_back({{}, {}});
        }
        if (kept.size() >= 2 && chance(0.2)) {  // the last two merge
            Blob a = kept[kept.size() - 2], b = kept.back();
            auto fa = from[from.size() - 2], fb = from.back();
            std::string ra = fa.first.empty() ? a.region : fa.first[0], rb = fb.first.empty() ? b.region : fb.first[0];
            std::string oa = fa.second.empty() ? a.outer : fa.second[0],
                        ob = fb.second.empty() ? b.outer : fb.second[0];
            bool newA = std::none_of(blobs.begin(), blobs.end(), [&](const Blob& x) { return x.region == ra; });
            bool newB = std::none_of(blobs.begin(), blobs.end(), [&](const Blob& x) { return x.region == rb; });
            if (!newA && !newB && ra != rb) {
                kept.pop_back();
                kept.pop_back();
                from.pop_back();
                from.pop_back();
                Blob m{fresh("r"), fresh("o"), "", a.x, a.y, a.r * 1.3};
                kept.push_back(m);
                from.push_back({{ra, rb}, {oa, ob}});
            }
        }
        while (chance(0.4)) {
            kept.push_back(Blob{fresh("r"), fresh("o"), chance(0.3) ? fresh("h") : "", u(rng) * 400, u(rng) * 400,
                                20 + u(rng) * 40});
            from.push_back({{}, {}});
        }
        for (std::size_t i = 0; i < kept.size(); ++i) {
            const Blob& b = kept[i];
            d.strokes.push_back(ring(b.outer, b.x, b.y, b.r, 8 + static_cast<int>(rng() % 8)));
            d.strokes.back().from = from[i].second;
            KeyRegion r = region(b.region, {b.outer});
            r.from = from[i].first;
            if (!b.hole.empty()) {
                d.strokes.push_back(ring(b.hole, b.x, b.y, b.r * 0.3));
                r.boundary.push_back(b.hole);
            }
            d.regions.push_back(r);
        }
        if (chance(0.3)) {  // an explicit depth order, shuffled
            for (const KeyStroke& s : d.strokes) d.order.push_back(s.id);
            for (const KeyRegion& r : d.regions) d.order.push_back(r.id);
            std::shuffle(d.order.begin(), d.order.end(), rng);
        }
        blobs = kept;
        keys.push_back(std::move(d));
    }
    return keys;
}

bool sameCurve(const std::vector<Sample>& in, bool closed, const std::vector<Sample>& out) {
    std::vector<Sample> want = in;
    if (closed && (want.front().x != want.back().x || want.front().y != want.back().y)) want.push_back(want.front());
    return want == out;
}

TEST(Animation, RandomKeyframedDrawingsBuildValidVacsWhoseKeySlicesAreTheDrawings) {
    std::size_t cases = 0, events = 0, splits = 0, merges = 0, holes = 0;
    for (std::uint32_t seed = 1; seed <= 300; ++seed) {
        std::mt19937 rng(seed);
        std::vector<KeyDrawing> keys = randomDrawings(rng);
        AnimationResult r = buildAnimation(keys);
        ASSERT_TRUE(r.ok()) << "seed " << seed << "\n" << formatAnimationErrors(r.errors);
        ASSERT_EQ(errorCount(r.layer), 0u) << "seed " << seed << "\n" << allErrors(r.layer);
        ++cases;
        for (const InbetweenEdge& e : r.layer.inbetweenEdges)
            if (e.closed ? (e.beforeCycle.isVertex() || e.afterCycle.isVertex())
                         : (e.beforePath.isVertex() || e.afterPath.isVertex()))
                ++events;
        std::map<Id, int> asBefore, asAfter;
        IdIndex all(r.layer);
        for (const InbetweenFace& f : r.layer.inbetweenFaces) {
            for (Id b : f.beforeFaces) splits += ++asBefore[b] == 2;
            for (Id a : f.afterFaces) merges += ++asAfter[a] == 2;
            if (f.beforeFaces.empty()) continue;
            for (const AnimatedCycle& c : f.cycles) {
                const InbetweenEdge& e = r.layer.inbetweenEdges[all.find(c.nodes[0].cell)->index];
                holes += e.beforeCycle.isVertex();
            }
        }
        Document doc;
        doc.layers.push_back(r.layer);
        DocumentEvaluator ev(doc);
        for (std::size_t k = 0; k < keys.size(); ++k) {
            SliceResult s = ev.slice(keys[k].time);
            ASSERT_TRUE(s.ok());
            const Layer& l = s.document.layers[0];
            IdIndex index(l);
            EXPECT_EQ(l.keyEdges.size(), keys[k].strokes.size()) << "seed " << seed << " key " << k;
            EXPECT_EQ(l.keyFaces.size(), keys[k].regions.size()) << "seed " << seed << " key " << k;
            std::vector<std::size_t> depth;  // depth of each item in the slice, in the drawing's order
            for (const KeyStroke& st : keys[k].strokes) {
                auto c = index.find(r.keyCells[k].at(st.id));
                ASSERT_TRUE(c && c->kind == CellKind::KeyEdge);
                const KeyEdge& e = l.keyEdges[c->index];
                EXPECT_EQ(e.closed, st.closed);
                EXPECT_TRUE(sameCurve(st.points, st.closed, e.curve)) << "seed " << seed << " " << st.id;
            }
            for (const KeyRegion& rg : keys[k].regions) {
                auto c = index.find(r.keyCells[k].at(rg.id));
                ASSERT_TRUE(c && c->kind == CellKind::KeyFace);
                const KeyFace& f = l.keyFaces[c->index];
                ASSERT_EQ(f.cycles.size(), rg.boundary.size());
                for (std::size_t b = 0; b < rg.boundary.size(); ++b) {
                    ASSERT_EQ(f.cycles[b].halfedges.size(), 1u);
                    EXPECT_EQ(f.cycles[b].halfedges[0].edge, r.keyCells[k].at(rg.boundary[b]));
                }
                EXPECT_EQ(f.winding, rg.winding);
            }
            if (!keys[k].order.empty()) {
                std::vector<Id> want, got;
                for (const std::string& id : keys[k].order) want.push_back(r.keyCells[k].at(id));
                for (CellRef c : l.order)
                    if (c.kind != CellKind::KeyVertex) got.push_back(l.idOf(c));
                EXPECT_EQ(got, want) << "seed " << seed << " key " << k;
            }
            if (k + 1 < keys.size()) EXPECT_TRUE(ev.slice((keys[k].time + keys[k + 1].time) / 2).ok());
        }
    }
    EXPECT_EQ(cases, 300u);
    EXPECT_GT(events, 100u);  // appearing and disappearing strokes are frequent
    EXPECT_GT(splits, 10u);
    EXPECT_GT(merges, 10u);
    EXPECT_GT(holes, 10u);  // holes appearing in regions that continue
}

TEST(Animation, DepthPlacementAndCycleHelpersForLayerBuilderUsers) {
    Layer l;
    LayerBuilder b(l);
    std::vector<Sample> c0, c1;
    for (int i = 0; i <= 8; ++i) {
        double a = 2 * 3.14159265358979323846 * i / 8;
        c0.push_back({50 + 20 * std::cos(a), 50 + 20 * std::sin(a), 1});
        c1.push_back({60 + 25 * std::cos(a), 50 + 25 * std::sin(a), 1});
    }
    c0.back() = c0.front();
    c1.back() = c1.front();
    Id e0 = b.keyClosedEdge(0, c0), e1 = b.keyClosedEdge(10, c1);
    Id f0 = b.keyFace(0, {halfedgeCycle({forward(e0)})}), f1 = b.keyFace(10, {halfedgeCycle({forward(e1)})});
    Id ie = b.inbetweenClosedEdge(halfedgeCycle({forward(e0)}), halfedgeCycle({forward(e1)}));
    Id face = b.inbetweenFace({f0}, {f1}, {timeChainCycle({{ie, Orientation::Forward}})});
    EXPECT_EQ(errorCount(l), 0u) << allErrors(l);
    ASSERT_TRUE(moveToBack(l, face));
    EXPECT_EQ(l.idOf(l.order.front()), face);
    ASSERT_TRUE(moveToFront(l, e0));
    EXPECT_EQ(l.idOf(l.order.back()), e0);
    ASSERT_TRUE(moveAbove(l, f1, face));
    EXPECT_EQ(l.idOf(l.order[1]), f1);
    const std::vector<CellRef> order = l.order;
    EditResult missing = moveAbove(l, 9998, 9999);
    ASSERT_FALSE(missing.ok());
    ASSERT_EQ(missing.diagnostics.size(), 2u);
    EXPECT_EQ(missing.diagnostics[0].code, Code::UnresolvedReference);
    EXPECT_EQ(missing.diagnostics[0].cells, std::vector<Id>{9998});
    EXPECT_EQ(missing.diagnostics[1].cells, std::vector<Id>{9999});
    EXPECT_NE(missing.message().find("UNRESOLVED_REFERENCE: no cell with id 9999"), std::string::npos)
        << missing.message();
    EXPECT_FALSE(moveAbove(l, f1, 9999));
    EditResult front = moveToFront(l, 9999);
    EXPECT_FALSE(front.ok());
    EXPECT_FALSE(moveToBack(l, 9999));
    EXPECT_EQ(l.order, order) << "a failed move changed the depth order";
    EXPECT_TRUE(moveAbove(l, f1, f1).ok()) << "a cell above itself stays where it is";
    EXPECT_EQ(l.order, order);
    EXPECT_EQ(errorCount(l), 0u);

    // ringCycle: a slit-free square between two keys whose sides are inbetween open edges.
    AnimatedCycle rc = ringCycle({{1, Orientation::None}, {2, Orientation::Forward}});
    ASSERT_EQ(rc.nodes.size(), 2u);
    EXPECT_EQ(rc.nodes[0].next, 2u);
    EXPECT_EQ(rc.nodes[0].previous, 2u);
    EXPECT_EQ(rc.nodes[1].next, 1u);
    AnimatedCycle tc =
        timeChainCycle({{1, Orientation::Forward}, {2, Orientation::Forward}, {3, Orientation::Forward}});
    EXPECT_EQ(tc.nodes[0].before, kNullLabel);
    EXPECT_EQ(tc.nodes[1].before, 1u);
    EXPECT_EQ(tc.nodes[1].after, 3u);
    EXPECT_EQ(tc.nodes[2].after, kNullLabel);
}

}  // namespace
}  // namespace vac
