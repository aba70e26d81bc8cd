// SPDX-License-Identifier: MIT
// Curves through VPaint and back (appendix A.3.4): an oracle of VPaint's load-time rule
// (written here from the format notes, independently of the exporter) applied to what the
// exporter writes. A written curve must be a fixed point of it, and a file VPaint loads and
// saves (six significant digits) must read back with the geometry written.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "vac/builder.hpp"
#include "vac/gen.hpp"
#include "vac/io.hpp"
#include "vac/validate.hpp"
#include "vpaint_util.hpp"

using namespace vac;

namespace {

// --- the oracle: VPaint's SculptCurve resampling on load, step ds = 5 -------------------
struct P {
    double x, y, w;
};
double norm(const P& a, const P& b) { return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y)); }

// eps is 0.5 in VPaint 1.6 and 1e-6 in 1.7.
std::vector<P> vpaintLoad(std::vector<P> c, bool closed, double eps) {
    const double ds = 5.0;
    if (c.size() >= 3) {
        const bool few = c.size() <= 4;
        std::vector<P> k{c[0]};
        for (std::size_t i = 1; i + 1 < c.size(); ++i) {
            double d = norm(c[i], k.back());
            if (few) {
                if (d < eps / 2) continue;
                if (d < eps) {  // pushed to distance eps along the same direction
                    P q = c[i];
                    q.x = k.back().x + (c[i].x - k.back().x) * eps / d;
                    q.y = k.back().y + (c[i].y - k.back().y) * eps / d;
                    k.push_back(q);
                    continue;
                }
            } else if (d < ds / 2) {
                continue;
            }
            k.push_back(c[i]);
        }
        k.push_back(c.back());
        if (k.size() >= 3 && norm(k[k.size() - 2], k.back()) < (few ? eps / 2 : ds / 4)) k.erase(k.end() - 2);
        c = k;
    }
    if (c.size() == 2) {
        double d = norm(c[0], c[1]);
        auto n = static_cast<std::size_t>(std::floor(d / ds)) + 2;
        std::vector<P> out;
        for (std::size_t i = 0; i < n; ++i) {
            double u = static_cast<double>(i) / static_cast<double>(n - 1);
            out.push_back(
                {c[0].x + u * (c[1].x - c[0].x), c[0].y + u * (c[1].y - c[0].y), c[0].w + u * (c[1].w - c[0].w)});
        }
        return out;
    }
    for (bool again = true; again && c.size() >= 3;) {
        again = false;
        std::vector<P> out{c[0]};
        const std::size_t n = c.size();
        for (std::size_t i = 0; i + 1 < n; ++i) {
            const P& p1 = c[i];
            const P& p2 = c[i + 1];
            if (norm(p1, p2) > ds) {
                P p0 = i > 0 ? c[i - 1] : closed ? c[n - 2] : p1;
                P p3 = i + 2 < n ? c[i + 2] : closed ? c[1] : p2;
                auto f = [](double a, double b, double cc, double d) {
                    return 9.0 / 16 * (b + cc) - 1.0 / 16 * (a + d);
                };
                out.push_back({f(p0.x, p1.x, p2.x, p3.x), f(p0.y, p1.y, p2.y, p3.y), f(p0.w, p1.w, p2.w, p3.w)});
                again = true;
            }
            out.push_back(p2);
        }
        c = out;
    }
    return c;
}

std::vector<P> points(const std::vector<Sample>& s) {
    std::vector<P> p;
    for (const Sample& x : s) p.push_back({x.x, x.y, x.width});
    return p;
}

bool sixDigits(double a, double b) {
    return std::fabs(a - b) <= 5e-6 * std::max(1.0, std::max(std::fabs(a), std::fabs(b)));
}

double round6(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return std::strtod(buf, nullptr);
}

// The key-edge curves of the .vec the exporter wrote, as our reader reads them back.
std::vector<KeyEdge> written(const Document& doc, std::string& vec, VecWriteReport& rep, bool lossy = true) {
    WriteOptions o;
    o.lossy = lossy;
    EXPECT_TRUE(writeVec(doc, o, vec, &rep).ok());
    Diagnostics d;
    ReadResult r = readVec(std::vector<char>(vec.begin(), vec.end()), ReadOptions{}, d);
    EXPECT_TRUE(r.ok()) << test::dump(d);
    std::vector<KeyEdge> e;
    for (const Layer& l : r.document.layers) e.insert(e.end(), l.keyEdges.begin(), l.keyEdges.end());
    return e;
}

// Both VPaint versions keep every written curve, and a VPaint save (six significant digits)
// reads back as the curve written.
void expectFixedPoints(const std::vector<KeyEdge>& edges, const char* what) {
    for (const KeyEdge& e : edges) {
        std::vector<P> c = points(e.curve);
        if (c.size() < 2) continue;
        for (double eps : {0.5, 1e-6}) {
            std::vector<P> loaded = vpaintLoad(c, e.closed, eps);
            ASSERT_EQ(loaded.size(), c.size()) << what << ": edge " << e.id << " eps " << eps;
            std::vector<P> saved = loaded;
            for (P& p : saved) p = {round6(p.x), round6(p.y), round6(p.w)};
            for (std::size_t i = 0; i < c.size(); ++i) {
                EXPECT_TRUE(sixDigits(saved[i].x, c[i].x) && sixDigits(saved[i].y, c[i].y) &&
                            sixDigits(saved[i].w, c[i].w))
                    << what << ": edge " << e.id << " sample " << i << " moved to " << saved[i].x << "," << saved[i].y;
            }
        }
    }
}

Document denseCurves() {
    Document d;
    d.layers.emplace_back();
    LayerBuilder b(d.layers[0]);
    // An open curve sampled every 0.3 units along a sine, a long straight segment, and a
    // closed circle of 400 samples.
    std::vector<Sample> wave;
    for (int i = 0; i <= 300; ++i) wave.push_back({0.3 * i, 10 * std::sin(0.01 * i), 2 + 0.001 * i});
    Id a = b.keyVertex(0, {wave.front().x, wave.front().y});
    Id z = b.keyVertex(0, {wave.back().x, wave.back().y});
    b.keyOpenEdge(0, a, z, wave);
    Id s = b.keyVertex(0, {0, 100});
    Id t = b.keyVertex(0, {103, 100});
    b.keyOpenEdge(0, s, t, {{0, 100, 1}, {1, 100, 1}, {103, 100, 3}});
    std::vector<Sample> circle;
    for (int i = 0; i < 400; ++i)
        circle.push_back({200 + 30 * std::cos(i * 2 * M_PI / 400), 50 + 30 * std::sin(i * 2 * M_PI / 400), 1});
    circle.push_back(circle.front());
    b.keyClosedEdge(0, circle);
    return d;
}

}  // namespace

// Dense and long-segment curves are written so that VPaint keeps them; the strict export
// refuses to thin them, the lossy one says how far samples moved.
TEST(VpaintCurves, WrittenCurvesAreFixedPointsOfVpaintsLoad) {
    Document d = denseCurves();
    std::string out, error;
    WriteResult refusal = writeVec(d, WriteOptions{}, out);
    EXPECT_FALSE(refusal.ok());
    error = refusal.message();
    EXPECT_NE(error.find("closer than 2.5"), std::string::npos) << error;
    std::string vec;
    VecWriteReport rep;
    std::vector<KeyEdge> e = written(d, vec, rep);
    expectFixedPoints(e, "dense curves");
    bool moved = false;
    for (const std::string& l : rep.lost) moved |= l.find("moved by at most") != std::string::npos;
    EXPECT_TRUE(moved);
    // The first and last samples stay, and the curve stays near the one given.
    ASSERT_EQ(e.size(), 3u);
    EXPECT_EQ(e[0].curve.front().x, 0.0);
    EXPECT_EQ(e[0].curve.back().x, 90.0);
    for (const Sample& s : e[0].curve) EXPECT_NEAR(s.y, 10 * std::sin(s.x / 30.0), 0.05);
    // The long straight segment is split on its line: nothing moved there.
    for (const Sample& s : e[1].curve) EXPECT_EQ(s.y, 100.0);
}

// Generated animations (the vac-gen benchmark documents) go through as well.
TEST(VpaintCurves, GeneratedAnimationsSurviveVpaint) {
    GenOptions g;
    g.strokes = 24;
    g.faces = 6;
    g.samples = 64;
    Document d = generateDocument(g).document;
    std::string vec;
    VecWriteReport rep;
    expectFixedPoints(written(d, vec, rep), "generated");
}

// VPaint's own curves are left as they are: they are fixed points already.
TEST(VpaintCurves, VpaintFilesAreWrittenUnchanged) {
    VAC_REQUIRE_TORUS();
    test::VecParsed p = test::importVecFile(test::torusPath("1.6"));
    ASSERT_TRUE(p.result.ok());
    std::string vec;
    VecWriteReport rep;
    std::vector<KeyEdge> e = written(p.result.document, vec, rep, false);
    EXPECT_TRUE(rep.lost.empty());
    std::size_t i = 0;
    for (const Layer& l : p.result.document.layers)
        for (const KeyEdge& k : l.keyEdges) {
            ASSERT_LT(i, e.size());
            EXPECT_TRUE(e[i++].curve == k.curve) << "edge " << k.id;
        }
    expectFixedPoints(e, "torus");
}

// What .vec cannot hold is never dropped in silence (A.3.2): the strict export refuses meta
// entries, the lossy one lists them, and vac-convert --lossy prints them.
TEST(VpaintCurves, MetaIsRefusedOrReported) {
    Document d;
    d.meta.push_back({"title", "a title"});
    d.layers.emplace_back();
    LayerBuilder(d.layers[0]).keyVertex(0, {0, 0});
    std::string out, error;
    WriteResult refusal = writeVec(d, WriteOptions{}, out);
    EXPECT_FALSE(refusal.ok());
    error = refusal.message();
    EXPECT_NE(error.find("meta"), std::string::npos) << error;
    std::string bytes;
    EXPECT_FALSE(encodeDocument(d, WriteOptions{Format::Vec}, bytes).ok());
    WriteOptions lossy{Format::Vec};
    lossy.lossy = true;
    std::vector<std::string> lost;
    ASSERT_TRUE(encodeDocument(d, lossy, bytes, &lost).ok());
    ASSERT_EQ(lost.size(), 1u);
    EXPECT_NE(lost[0].find("meta"), std::string::npos);
}

TEST(VpaintCurves, NonFiniteNumbersAreAnErrorThatSaysWhere) {
    Document d;
    d.layers.emplace_back();
    LayerBuilder b(d.layers[0]);
    Id v = b.keyVertex(0, {0, 0});
    Id e = b.keyOpenEdge(0, v, v, {{0, 0, 1}, {NAN, 1, 1}, {0, 0, 1}});
    const std::string where = "not finite (layer 0, cell " + std::to_string(e) + ")";
    for (bool lossy : {false, true}) {
        WriteOptions o;
        o.lossy = lossy;
        std::string out;
        VecWriteReport rep;
        WriteResult w = writeVec(d, o, out, &rep);
        EXPECT_FALSE(w.ok());
        EXPECT_TRUE(w.has(Code::UnwritableValue));
        EXPECT_TRUE(out.empty());
        EXPECT_NE(w.message().find(where), std::string::npos) << w.message();
    }
}

TEST(VpaintCurves, ConvertLossyFlag) {
    std::string in = test::sourcePath("conformance/valid/key-cells.vac");
    std::string out = std::string(VAC_BINARY_DIR) + "/tests/key-cells-lossy.vec";
    std::remove(out.c_str());
    std::string log;
    EXPECT_EQ(test::run(test::tool("vac-convert") + " " + in + " " + out, &log), 2);
    EXPECT_NE(log.find("winding"), std::string::npos) << log;
    EXPECT_EQ(test::run(test::tool("vac-convert") + " --lossy " + in + " " + out, &log), 0) << log;
    EXPECT_NE(log.find("warning: lost in .vec: meta entries"), std::string::npos) << log;
    EXPECT_EQ(test::run(test::tool("vac-validate") + " --quiet " + out, &log), 0) << log;
    EXPECT_EQ(test::run(test::tool("vac-convert") + " --lossy " + in + " " + out + ".vac", &log), 2);
    EXPECT_NE(log.find("--lossy applies to the .vec encoding"), std::string::npos) << log;
    std::string help;
    test::run(test::tool("vac-convert") + " --help", &help);
    EXPECT_NE(help.find("--lossy"), std::string::npos);
}
