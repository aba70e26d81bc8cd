// SPDX-License-Identifier: MIT
// The evaluator (spec/evaluation.md 6.2-6.11) and the evaluated-geometry checks (6.14).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "test_util.hpp"
#include "eval/cycle_index.hpp"
#include "validate/context.hpp"
#include "vac/builder.hpp"
#include "vac/gen.hpp"
#include "eval/engine.hpp"
#include "vac/validate.hpp"

namespace vac {
namespace {

std::vector<Sample> line(Vec2 a, Vec2 b, int n, double w = 2) {
    std::vector<Sample> c;
    for (int i = 0; i < n; ++i) {
        double f = static_cast<double>(i) / (n - 1);
        c.push_back(Sample{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), w});
    }
    return c;
}

CellRef refOf(const Layer& l, Id id) { return *IdIndex(l).find(id); }

// 6.5, 6.6: two keys give linear motion at constant speed.
TEST(Eval, TwoKeysMoveLinearly) {
    Layer l;
    LayerBuilder b(l);
    Id a = b.keyVertex(0, {0, 0});
    Id c = b.keyVertex(10, {100, 50});
    Id v = b.inbetweenVertex(a, c);
    EvalEngine ev(l);
    EXPECT_DOUBLE_EQ(ev.tangent(refOf(l, a)).x, 10.0);
    EXPECT_DOUBLE_EQ(ev.tangent(refOf(l, c)).y, 5.0);
    for (double t : {0.0, 1.0, 2.5, 7.0, 10.0}) {
        auto p = ev.vertexPosition(refOf(l, v), t);
        ASSERT_TRUE(p);
        EXPECT_NEAR(p->x, 10 * t, 1e-12);
        EXPECT_NEAR(p->y, 5 * t, 1e-12);
    }
}

// 6.5: the tangent is the mean of the slopes of every inbetween vertex at the key vertex.
TEST(Eval, TangentIsTheMeanSlopeAndHermiteInterpolates) {
    Layer l;
    LayerBuilder b(l);
    Id k0 = b.keyVertex(0, {0, 0});
    Id k1 = b.keyVertex(10, {100, 0});
    Id k2 = b.keyVertex(20, {100, 100});
    Id v1 = b.inbetweenVertex(k0, k1);
    b.inbetweenVertex(k1, k2);
    EvalEngine ev(l);
    Vec2 q = ev.tangent(refOf(l, k1));
    EXPECT_DOUBLE_EQ(q.x, 5.0);  // (10 + 0) / 2
    EXPECT_DOUBLE_EQ(q.y, 5.0);  // (0 + 10) / 2
    // Hermite at u = 1/2: (p1 + p2) / 2 + dt (m1 - m2) / 8.
    auto p = ev.vertexPosition(refOf(l, v1), 5);
    ASSERT_TRUE(p);
    EXPECT_NEAR(p->x, 50 + 10 * (10 - 5) / 8.0, 1e-12);
    EXPECT_NEAR(p->y, 0 + 10 * (0 - 5) / 8.0, 1e-12);
    EXPECT_EQ(ev.vertexPosition(refOf(l, v1), 10)->x, 100.0);  // exact at the key
}

// 6.4, 6.8: the sampling rule, exact ends and the linear warp.
TEST(Eval, OpenInbetweenEdgeSamplingAndWarp) {
    Layer l;
    LayerBuilder b(l);
    Id a0 = b.keyVertex(0, {0, 0}), b0 = b.keyVertex(0, {100, 0});
    Id e0 = b.keyOpenEdge(0, a0, b0, line({0, 0}, {100, 0}, 5, 2));
    Id a1 = b.keyVertex(10, {0, 100}), b1 = b.keyVertex(10, {300, 100});
    Id e1 = b.keyOpenEdge(10, a1, b1, line({0, 100}, {300, 100}, 3, 6));
    Id va = b.inbetweenVertex(a0, a1), vb = b.inbetweenVertex(b0, b1);
    Id e = b.inbetweenOpenEdge(halfedgePath({forward(e0)}), halfedgePath({forward(e1)}), {{va}}, {{vb}});
    EvalEngine ev(l);
    CellRef r = refOf(l, e);
    EXPECT_EQ(ev.sampleCount(r), 152u);  // floor(300 / 2) + 2
    std::vector<Sample> c;
    ASSERT_TRUE(ev.edgeCurve(r, 5, c));
    ASSERT_EQ(c.size(), 152u);
    auto pa = ev.vertexPosition(refOf(l, va), 5), pb = ev.vertexPosition(refOf(l, vb), 5);
    EXPECT_EQ(c.front().x, pa->x);
    EXPECT_EQ(c.front().y, pa->y);
    EXPECT_EQ(c.back().x, pb->x);
    EXPECT_EQ(c.back().y, pb->y);
    EXPECT_NEAR(c[75].width, 4.0, 1e-12);  // widths blend linearly in time
    for (std::size_t i = 1; i < c.size(); ++i) EXPECT_GT(c[i].x, c[i - 1].x);
    // At t1 the curve is the before path, uniformly resampled.
    ASSERT_TRUE(ev.edgeCurve(r, 0, c));
    EXPECT_NEAR(c[1].x, 100.0 / 151, 1e-12);
    EXPECT_EQ(c[1].y, 0.0);
}

// 6.3, 6.9: cycles start at s0, close exactly, and a Steiner side keeps the other widths.
TEST(Eval, ClosedInbetweenEdgeStartsAtS0AndShrinksToAPoint) {
    Layer l;
    LayerBuilder b(l);
    std::vector<Sample> square{{0, 0, 3}, {100, 0, 3}, {100, 100, 3}, {0, 100, 3}, {0, 0, 3}};
    Id c0 = b.keyClosedEdge(0, square);
    Id p = b.keyVertex(10, {50, 50});
    Id ce = b.inbetweenClosedEdge(halfedgeCycle({forward(c0)}, 0.25), steinerCycle(p));
    EvalEngine ev(l);
    std::vector<Sample> c;
    ASSERT_TRUE(ev.edgeCurve(refOf(l, ce), 0, c));
    EXPECT_EQ(c.size(), 202u);            // floor(400 / 2) + 2
    EXPECT_NEAR(c.front().x, 100, 1e-9);  // a quarter of the way round
    EXPECT_NEAR(c.front().y, 0, 1e-9);
    EXPECT_EQ(c.front().x, c.back().x);
    EXPECT_EQ(c.front().y, c.back().y);
    ASSERT_TRUE(ev.edgeCurve(refOf(l, ce), 7.5, c));
    EXPECT_NEAR(c.front().x, 0.25 * 100 + 0.75 * 50, 1e-9);
    for (const Sample& s : c) EXPECT_EQ(s.width, 3.0);
}

// 6.12: the interval index answers exactly what a full scan answers.
TEST(Eval, IntervalIndexAgreesWithAFullScan) {
    Layer l;
    LayerBuilder b(l);
    std::mt19937 rng(7);
    std::vector<Id> keys;
    for (int i = 0; i < 300; ++i) keys.push_back(b.keyVertex(static_cast<double>(rng() % 60), {0, 0}));
    for (int i = 0; i < 600; ++i) {
        Id a = keys[rng() % keys.size()], c = keys[rng() % keys.size()];
        b.inbetweenVertex(a, c);  // some have t1 >= t2: never alive
    }
    EvalEngine ev(l);
    EngineOptions noIndex;
    noIndex.timeIndex = false;  // cellsAt() scans instead
    EvalEngine scan(l, noIndex);
    IdIndex index(l);
    for (double t = -1; t <= 61; t += 0.25) {
        auto fast = ev.cellsAt(t);
        auto slow = cellsAt(l, index, t);
        ASSERT_EQ(fast.size(), slow.size()) << t;
        for (std::size_t k = 0; k < fast.size(); ++k) EXPECT_EQ(fast[k], slow[k]) << t;
        EXPECT_EQ(scan.cellsAt(t), fast) << t;
    }
    EXPECT_TRUE(ev.cellsAt(std::nan("")).empty());
    EXPECT_TRUE(scan.keyTimes().empty());
}

// Malformed animated cycles end with an error, never a hang (6.10).
TEST(Eval, MalformedAnimatedCyclesTerminate) {
    Layer l;
    LayerBuilder b(l);
    std::vector<Sample> sq{{0, 0, 1}, {10, 0, 1}, {10, 10, 1}, {0, 0, 1}};
    Id k0 = b.keyClosedEdge(0, sq), k1 = b.keyClosedEdge(10, sq);
    Id ice = b.inbetweenClosedEdge(halfedgeCycle({forward(k0)}), halfedgeCycle({forward(k1)}));
    Id k2 = b.keyClosedEdge(20, sq);
    EvalEngine ev(l);
    FaceCycle out;
    detail::WalkScratch walk;
    EvalError err = EvalError::None;
    // next never comes back to node 1.
    AnimatedCycle open{{{1, ice, Orientation::Forward, 2, 2, kNullLabel, kNullLabel},
                        {2, ice, Orientation::Forward, 2, 2, kNullLabel, kNullLabel}}};
    EXPECT_FALSE(ev.animatedCycleAt(open, 5, out, walk, &err));
    EXPECT_EQ(err, EvalError::OpenOrbit);
    // before/after links that ping-pong without reaching t.
    AnimatedCycle pingPong{{{1, k2, Orientation::Forward, 1, 1, 2, 2}, {2, k2, Orientation::Forward, 2, 2, 1, 1}}};
    EXPECT_FALSE(ev.animatedCycleAt(pingPong, 5, out, walk, &err));
    EXPECT_EQ(err, EvalError::NoNodeAtTime);
    AnimatedCycle empty;
    EXPECT_FALSE(ev.animatedCycleAt(empty, 5, out, walk, &err));
    EXPECT_EQ(err, EvalError::EmptyCycle);
    AnimatedCycle fine{{{1, ice, Orientation::Backward, 1, 1, kNullLabel, kNullLabel}}};
    ASSERT_TRUE(ev.animatedCycleAt(fine, 5, out, walk, &err));
    EXPECT_EQ(out.kind, CycleKind::Simple);
    EXPECT_EQ(out.maxGap, 0.0);
    EXPECT_FALSE(out.halfedges[0].forward);
}

// --- 6.14: the evaluated-geometry checks ------------------------------------------------

std::string replaced(std::string s, const std::string& from, const std::string& to) {
    auto at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) s.replace(at, from.size(), to);
    return s;
}

std::string morphWith(const std::string& from, const std::string& to) {
    return replaced(test::readText(test::sourcePath("conformance/valid/eval-face-morph.vac")), from, to);
}

TEST(EvaluatedGeometry, ValidFilesHaveNoDeviation) {
    for (const std::string& f : test::filesIn("conformance/valid", ".vac")) {
        auto p = test::parseAndValidate(test::readText(f));
        EXPECT_FALSE(test::hasCode(p.diags, Code::InbetweenBoundaryDeviation)) << f << test::dump(p.diags);
        EXPECT_FALSE(test::hasCode(p.diags, Code::FaceCycleGap)) << f << test::dump(p.diags);
        EXPECT_FALSE(test::hasCode(p.diags, Code::FaceCycleUndefined)) << f << test::dump(p.diags);
    }
}

// The other families report topology errors and mark the cells broken, so the evaluated
// checks stay silent there (no cascade); run alone, they still see what the error does to
// the geometry.
void evaluatedOnly(const Document& doc, const ValidateOptions& o, Diagnostics& d) {
    detail::LayerContext ctx(doc, 0, o, d, nullptr);
    detail::checkEvaluatedGeometry(ctx);
}

std::string offPathMorph() {
    // Inbetween edge 19 starts at inbetween vertex 22, which starts at a vertex that is not
    // the start of its before path: the edge misses its boundary at t=0, the face leaks.
    std::string s = morphWith(R"(<inbetween-open-edge id="19" before="5+" after="12+" start="16")",
                              R"(<inbetween-open-edge id="19" before="5+" after="12+" start="22")");
    return replaced(s, "<inbetween-vertex id=\"15\"",
                    "<key-vertex id=\"23\" time=\"0\" position=\"310 190\"/>\n"
                    "<inbetween-vertex id=\"22\" before=\"23\" after=\"9\"/>\n<inbetween-vertex id=\"15\"");
}

TEST(EvaluatedGeometry, AnimatedVertexAwayFromThePathEnd) {
    auto p = test::parseAndValidate(offPathMorph());
    ASSERT_TRUE(p.result.ok()) << test::dump(p.diags);
    EXPECT_TRUE(test::hasCode(p.diags, Code::AnimatedVertexMismatch)) << test::dump(p.diags);
    EXPECT_FALSE(test::hasCode(p.diags, Code::InbetweenBoundaryDeviation)) << test::dump(p.diags);
    EXPECT_FALSE(test::hasCode(p.diags, Code::FaceCycleGap)) << test::dump(p.diags);

    Diagnostics d(DiagnosticsOptions{});
    evaluatedOnly(p.result.document, ValidateOptions{}, d);
    ASSERT_TRUE(test::hasCode(d, Code::InbetweenBoundaryDeviation)) << test::dump(d);
    ASSERT_TRUE(test::hasCode(d, Code::FaceCycleGap)) << test::dump(d);
    for (const Diagnostic& x : d.items()) {
        ASSERT_TRUE(x.time);
        if (x.code == Code::InbetweenBoundaryDeviation) {
            EXPECT_EQ(x.cells.front(), 19u);
            EXPECT_NE(x.message.find("off its path's start vertex: worst deviation 14.1421 at t=0"), std::string::npos)
                << x.message;
            EXPECT_EQ(*x.time, 0.0);
        } else {
            EXPECT_EQ(x.cells.front(), 21u);
        }
    }
    Diagnostics loose(DiagnosticsOptions{});
    ValidateOptions o;
    o.tolerance = 1.0;  // 14.14 <= 1 * 300: accepted
    evaluatedOnly(p.result.document, o, loose);
    EXPECT_FALSE(test::hasCode(loose, Code::InbetweenBoundaryDeviation)) << test::dump(loose);
    Diagnostics off(DiagnosticsOptions{});
    o.geometry = false;
    evaluatedOnly(p.result.document, o, off);
    EXPECT_EQ(off.items().size(), 0u);
}

TEST(EvaluatedGeometry, AnimatedCycleWithoutANodeAtSomeTime) {
    // The face lives on (0, 10) but its only node is a key edge at t = 0.
    auto p = test::parseAndValidate(morphWith(
        R"(cycles="[1:(18+,6,2,_,_) 2:(16,1,3,_,_) 3:(19+,2,4,_,_) 4:(17,3,5,_,_) 5:(20+,4,6,_,_) 6:(15,5,1,_,_)]")",
        R"(cycles="[1:(4+,1,1,_,_)]")"));
    ASSERT_TRUE(p.result.ok());
    EXPECT_FALSE(test::hasCode(p.diags, Code::FaceCycleUndefined)) << "cascade: " << test::dump(p.diags);
    Diagnostics d(DiagnosticsOptions{});
    evaluatedOnly(p.result.document, ValidateOptions{}, d);
    EXPECT_TRUE(test::hasCode(d, Code::FaceCycleUndefined)) << test::dump(d);
}

// curveMagnitude() (integer maxima of the bit patterns) is the largest |v| of every x, y and
// width, or +inf as soon as one is not finite, for every length and position.
TEST(Eval, CurveMagnitudeIsTheLargestAbsoluteValue) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> value(-1e6, 1e6);
    const double odd[] = {INFINITY, -INFINITY, NAN, -0.0, 1e308, -1e-310};
    for (int trial = 0; trial < 2000; ++trial) {
        std::vector<Sample> c(static_cast<std::size_t>(trial % 11));
        for (Sample& s : c) s = Sample{value(rng), value(rng), value(rng)};
        if (!c.empty() && trial % 3 == 0) {
            double* v = &c[static_cast<std::size_t>(rng()) % c.size()].x;
            v[rng() % 3] = odd[rng() % 6];
        }
        double want = 0.0;
        bool finite = true;
        for (const Sample& s : c)
            for (double v : {s.x, s.y, s.width}) {
                finite = finite && std::isfinite(v);
                want = std::max(want, std::fabs(v));
            }
        double got = curveMagnitude(c);
        if (!finite) EXPECT_EQ(got, INFINITY) << trial;
        else EXPECT_TRUE(sameBits(got, want)) << trial << ": " << got << " != " << want;
    }
}

// The validator's fast paths (6.14) give what full evaluation gives: the junction walk the
// same kind, cells and gaps as animatedCycleAt (also through a prepared cycle and from an
// evaluator without cell caches, as the validator builds it), edgeBound() a true bound of
// every curve, layerEdgeBound() at least every edgeBound(), and provenFinite() the same answer
// with and without the layer-wide proof.
void expectFastPathsAgree(const Layer& l, const std::string& what) {
    EvalEngine ev(l);
    IdIndex index(l);
    EngineOptions lazyOptions;
    lazyOptions.timeIndex = false;
    lazyOptions.cellCache = false;
    std::vector<double> magnitudes;
    for (const KeyEdge& e : l.keyEdges) magnitudes.push_back(curveMagnitude(e.curve));
    EvalEngine lazy(l, index, lazyOptions), given(l, index, lazyOptions, &magnitudes);
    EXPECT_EQ(ev.layerEdgeBound(), lazy.layerEdgeBound()) << what;
    EXPECT_EQ(ev.layerEdgeBound(), given.layerEdgeBound()) << what;
    detail::CycleIndex prepared;
    std::vector<double> times;
    for (double k : ev.keyTimes()) {
        times.push_back(k);
        times.push_back(std::nextafter(k, -INFINITY));
        times.push_back(std::nextafter(k, INFINITY));
    }
    for (std::size_t k = 0; k + 1 < ev.keyTimes().size(); ++k)
        for (double f : {0.1337, 0.5, 0.9})
            times.push_back(ev.keyTimes()[k] + f * (ev.keyTimes()[k + 1] - ev.keyTimes()[k]));
    FaceCycle full, fast;
    detail::WalkScratch walk;
    for (const InbetweenFace& f : l.inbetweenFaces)
        for (const AnimatedCycle& c : f.cycles)
            for (double t : times) {
                EvalError e1 = EvalError::None, e2 = EvalError::None;
                bool ok1 = ev.animatedCycleAt(c, t, full, walk, &e1);
                bool ok2 = ev.animatedCycleJunctions(c, t, fast, walk, &e2);
                ASSERT_EQ(ok1, ok2) << what << " face " << f.id << " t=" << t;
                EXPECT_EQ(e1, e2) << what << " face " << f.id << " t=" << t;
                if (!ok1) continue;
                EXPECT_EQ(full.kind, fast.kind) << what << " face " << f.id;
                EXPECT_EQ(full.halfedges, fast.halfedges) << what << " face " << f.id;
                EXPECT_EQ(full.vertex, fast.vertex) << what << " face " << f.id;
                EXPECT_EQ(full.maxGap, fast.maxGap) << what << " face " << f.id << " t=" << t;
                EXPECT_LE(fast.points.size(), full.points.size()) << what;
            }
    for (const InbetweenFace& f : l.inbetweenFaces)
        for (const AnimatedCycle& c : f.cycles) {
            lazy.prepareCycle(c, prepared);
            for (double t : times) {
                EvalError e1 = EvalError::None, e2 = EvalError::None;
                bool ok1 = ev.animatedCycleAt(c, t, full, walk, &e1);
                bool ok2 = lazy.animatedCycleJunctions(c, prepared, t, fast, walk, &e2);
                ASSERT_EQ(ok1, ok2) << what << " face " << f.id << " t=" << t << " (prepared)";
                EXPECT_EQ(e1, e2) << what << " face " << f.id << " t=" << t << " (prepared)";
                if (!ok1) continue;
                EXPECT_EQ(full.kind, fast.kind) << what << " face " << f.id << " (prepared)";
                EXPECT_EQ(full.halfedges, fast.halfedges) << what << " face " << f.id << " (prepared)";
                EXPECT_EQ(full.vertex, fast.vertex) << what << " face " << f.id << " (prepared)";
                EXPECT_EQ(full.maxGap, fast.maxGap) << what << " face " << f.id << " t=" << t << " (prepared)";
            }
        }
    for (std::uint32_t i = 0; i < l.keyEdges.size(); ++i) {
        CellRef r{CellKind::KeyEdge, i};
        EXPECT_EQ(ev.edgeBound(r), lazy.edgeBound(r)) << what;
        EXPECT_LE(*ev.edgeBound(r), ev.layerEdgeBound()) << what;
        EXPECT_EQ(ev.provenFinite(r), lazy.provenFinite(r)) << what;
    }
    for (std::uint32_t i = 0; i < l.inbetweenEdges.size(); ++i) {
        CellRef r{CellKind::InbetweenEdge, i};
        auto bound = ev.edgeBound(r);
        EXPECT_EQ(bound, lazy.edgeBound(r)) << what;
        EXPECT_EQ(bound, given.edgeBound(r)) << what;
        if (bound) EXPECT_LE(*bound, ev.layerEdgeBound()) << what << " edge " << l.inbetweenEdges[i].id;
        bool proven = bound && *bound < kSafeMagnitude;
        EXPECT_EQ(proven, ev.provenFinite(r)) << what << " edge " << l.inbetweenEdges[i].id;
        EXPECT_EQ(proven, lazy.provenFinite(r)) << what << " edge " << l.inbetweenEdges[i].id;
        EXPECT_EQ(ev.span(r).has_value(), lazy.span(r).has_value()) << what;
    }
    std::vector<Sample> curve;
    for (std::uint32_t i = 0; i < l.inbetweenEdges.size(); ++i) {
        CellRef r{CellKind::InbetweenEdge, i};
        auto bound = ev.edgeBound(r);
        auto span = ev.span(r);
        if (!bound || !span) continue;
        for (double t : times) {
            if (t < span->first || t > span->last) continue;
            ASSERT_TRUE(ev.edgeCurve(r, t, curve))
                << what << " edge " << l.inbetweenEdges[i].id << ": bounded but unevaluable";
            for (const Sample& s : curve) {
                EXPECT_LE(std::fabs(s.x), *bound) << what;
                EXPECT_LE(std::fabs(s.y), *bound) << what;
                EXPECT_LE(std::fabs(s.width), *bound) << what;
            }
        }
    }
}

TEST(EvaluatedGeometry, FastPathsAgreeWithFullEvaluation) {
    std::size_t files = 0;
    for (const char* dir : {"conformance/valid", "conformance/invalid"})
        for (const std::string& f : test::filesIn(dir, ".vac")) {
            auto p = test::parseAndValidate(test::readText(f));
            if (!p.result.ok()) continue;
            ++files;
            for (const Layer& l : p.result.document.layers) expectFastPathsAgree(l, f);
        }
    EXPECT_GT(files, 50u);  // every valid file and the invalid ones that read
    for (GenPreset preset : {GenPreset::Long, GenPreset::Huge}) {
        GenOptions o;
        o.preset = preset;
        o.strokes = 24;
        o.faces = 12;
        o.seed = 7;
        Document doc = generateDocument(o).document;
        expectFastPathsAgree(doc.layers[0], "generated");
        // One far key vertex defeats the layer-wide proof (layerEdgeBound() >= 10^150): every
        // edge is then proven on its own, with the same validation result.
        Diagnostics before(DiagnosticsOptions{});
        std::uint64_t errors = validate(doc, ValidateOptions{}, before).errors;
        LayerBuilder(doc.layers[0]).keyVertex(0, {1e200, 0});
        EXPECT_GE(EvalEngine(doc.layers[0]).layerEdgeBound(), kSafeMagnitude);
        expectFastPathsAgree(doc.layers[0], "generated, far vertex");
        Diagnostics after(DiagnosticsOptions{});
        EXPECT_EQ(validate(doc, ValidateOptions{}, after).errors, errors) << test::dump(after);
        EXPECT_EQ(before.items().size(), after.items().size()) << test::dump(after);
    }
    // Invalid geometry with gaps (run alone, 6.14).
    auto p = test::parseAndValidate(offPathMorph());
    ASSERT_TRUE(p.result.ok());
    expectFastPathsAgree(p.result.document.layers[0], "off-path morph");
}

TEST(EvaluatedGeometry, OverflowingInterpolationIsReported) {
    // Every number is finite and every local check passes, but the tangents overflow: the
    // inbetween vertices run through infinity (6.5, 6.6).
    Document doc;
    doc.layers.emplace_back();
    Layer& l = doc.layers.back();
    LayerBuilder b(l);
    Id a0 = b.keyVertex(0, {-1e308, 0}), b0 = b.keyVertex(0, {-1e308, 10});
    Id e0 = b.keyOpenEdge(0, a0, b0, line({-1e308, 0}, {-1e308, 10}, 3));
    Id a1 = b.keyVertex(1, {1e308, 0}), b1 = b.keyVertex(1, {1e308, 10});
    Id e1 = b.keyOpenEdge(1, a1, b1, line({1e308, 0}, {1e308, 10}, 3));
    Id va = b.inbetweenVertex(a0, a1), vb = b.inbetweenVertex(b0, b1);
    Id e = b.inbetweenOpenEdge(halfedgePath({forward(e0)}), halfedgePath({forward(e1)}), {{va}}, {{vb}});
    Diagnostics d(DiagnosticsOptions{});
    validate(doc, ValidateOptions{}, d);
    // 6.14.1: the inbetween vertices' bounds are not finite; they are reported, and the edge
    // built on them is not evaluated (9.7, rule 4).
    ASSERT_TRUE(test::hasCode(d, Code::EvaluationOverflow)) << test::dump(d);
    ASSERT_EQ(d.items().size(), 2u) << test::dump(d);
    EXPECT_EQ(d.items()[0].cells.front(), va);
    EXPECT_EQ(d.items()[1].cells.front(), vb);
    EXPECT_FALSE(test::hasCode(d, Code::InbetweenBoundaryDeviation)) << test::dump(d);
    EXPECT_NE(d.items()[0].message.find("not finite"), std::string::npos);
    (void)e;

    // The evaluated tier can be turned off on its own (ValidateOptions::evaluated).
    Diagnostics quiet(DiagnosticsOptions{});
    ValidateOptions noEval;
    noEval.evaluated = false;
    validate(doc, noEval, quiet);
    EXPECT_FALSE(test::hasCode(quiet, Code::InbetweenBoundaryDeviation)) << test::dump(quiet);
    EXPECT_FALSE(test::hasCode(quiet, Code::EvaluationOverflow)) << test::dump(quiet);
}

// The public Evaluator: statuses instead of booleans, checked handles, one closed-curve
// convention for edge curves and face cycles.
TEST(PublicEvaluator, StatusesHandlesAndClosedCurves) {
    Layer l;
    LayerBuilder b(l);
    Id ce = b.keyClosedEdge(0, {{0, 0, 1}, {10, 0, 1}, {10, 10, 1}, {0, 0, 1}});
    Id f = b.keyFace(0, {halfedgeCycle({forward(ce)})});
    Id v = b.keyVertex(0, {3, 4});
    Evaluator ev(l);
    std::vector<Sample> curve;
    ASSERT_TRUE(ev.edgeCurve(refOf(l, ce), 0, curve).ok());
    ASSERT_GE(curve.size(), 2u);
    EXPECT_EQ(curve.front(), curve.back());
    std::vector<FaceCycle> cycles;
    ASSERT_TRUE(ev.faceCycles(refOf(l, f), 0, cycles));
    ASSERT_EQ(cycles.size(), 1u);
    ASSERT_GE(cycles[0].points.size(), 2u);
    EXPECT_EQ(cycles[0].points.front(), cycles[0].points.back());
    Vec2 p;
    ASSERT_TRUE(ev.vertexPosition(refOf(l, v), 0, p).ok());
    EXPECT_EQ(p, (Vec2{3, 4}));
    // A handle that names no cell is an error, never a crash.
    const CellRef nowhere{CellKind::InbetweenEdge, 7};
    EXPECT_EQ(ev.edgeCurve(nowhere, 0, curve).error, EvalError::BadReference);
    EXPECT_EQ(ev.vertexPosition(nowhere, 0, p).error, EvalError::BadReference);
    EXPECT_FALSE(ev.timeSpan(nowhere));
    EXPECT_FALSE(ev.existsAt(nowhere, 0));
    EXPECT_FALSE(ev.timeSpan(CellRef{static_cast<CellKind>(3), 0}));
    EXPECT_TRUE(ev.existsAt(refOf(l, v), 0));
    EXPECT_FALSE(ev.existsAt(refOf(l, v), 1));
    EXPECT_STREQ(evalErrorName(EvalError::NotAlive), "not-alive");
}

}  // namespace
}  // namespace vac
