// SPDX-License-Identifier: MIT
// SVG pictures as key drawings (include/vac/svg_import.hpp, spec/authoring.md 13.5), files
// written the way Inkscape writes them, and SVG out of the renderer read back in.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "test_util.hpp"
#include "vac/animation.hpp"
#include "vac/io.hpp"
#include "vac/render.hpp"
#include "vac/slice.hpp"
#include "vac/svg.hpp"
#include "vac/svg_import.hpp"

namespace vac {
namespace {

const char* kInkscapeHead = R"SVG(<?xml version="1.0" encoding="UTF-8" standalone="no"?>
<!-- Created with Inkscape (http://www.inkscape.org/) -->
<svg width="210mm" height="297mm" viewBox="0 0 210 297" version="1.1" id="svg5"
   inkscape:version="1.2.2 (b0a8486541, 2022-12-01)" sodipodi:docname="drawing.svg"
   xmlns:inkscape="http://www.inkscape.org/namespaces/inkscape"
   xmlns:sodipodi="http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd"
   xmlns="http://www.w3.org/2000/svg" xmlns:svg="http://www.w3.org/2000/svg"
   xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#" xmlns:cc="http://creativecommons.org/ns#">
  <sodipodi:namedview id="namedview7" pagecolor="#ffffff" bordercolor="#666666" inkscape:zoom="0.7"
     inkscape:current-layer="layer1" />
  <defs id="defs2" />
  <metadata id="metadata5"><rdf:RDF><cc:Work rdf:about=""><dc:format xmlns:dc="http://purl.org/dc/elements/1.1/">image/svg+xml</dc:format></cc:Work></rdf:RDF></metadata>
)SVG";

std::string inkscape(const std::string& body) { return kInkscapeHead + body + "</svg>\n"; }

const KeyStroke* stroke(const KeyDrawing& d, const std::string& id) {
    for (const KeyStroke& s : d.strokes)
        if (s.id == id) return &s;
    return nullptr;
}
const KeyRegion* region(const KeyDrawing& d, const std::string& id) {
    for (const KeyRegion& r : d.regions)
        if (r.id == id) return &r;
    return nullptr;
}

TEST(SvgImport, InkscapeLayerWithStyleAttributesAndRelativePaths) {
    SvgImport in = readSvgDrawing(inkscape(R"SVG(
  <g inkscape:label="Layer 1" inkscape:groupmode="layer" id="layer1" transform="translate(-10,-20)">
    <path style="fill:#ff0000;fill-opacity:0.5;stroke:#000000;stroke-width:2;stroke-linecap:butt;stroke-linejoin:miter"
       d="m 30,40 h 50 v 40 h -50 z" id="box" inkscape:connector-curvature="0" />
    <path sodipodi:type="arc" style="fill:none;stroke:#0000ff;stroke-width:1.5" id="ring"
       sodipodi:cx="120" sodipodi:cy="80" sodipodi:rx="20" sodipodi:ry="20"
       d="M 140,80 A 20,20 0 0 1 120,100 20,20 0 0 1 100,80 20,20 0 0 1 120,60 20,20 0 0 1 140,80 Z" />
    <path style="fill:none;stroke:#00ff00;stroke-width:3" d="M 40,150 C 60,120 90,180 110,150 S 150,120 170,150"
       id="wave" sodipodi:nodetypes="ccc" />
  </g>)SVG"));
    ASSERT_TRUE(in.ok()) << in.error;
    EXPECT_TRUE(in.warnings.empty()) << formatSvgWarnings(in.warnings);
    ASSERT_TRUE(in.canvas);
    EXPECT_EQ(in.canvas->width, 210);
    const KeyStroke* box = stroke(in.drawing, "box");
    ASSERT_TRUE(box);
    EXPECT_TRUE(box->closed);
    ASSERT_EQ(box->points.size(), 4u);  // the closing point is implicit
    EXPECT_EQ(box->points[0].x, 20);    // translated by (-10, -20)
    EXPECT_EQ(box->points[0].y, 20);
    EXPECT_EQ(box->points[2].x, 70);
    EXPECT_EQ(box->points[2].y, 60);
    EXPECT_EQ(box->points[0].width, 2);
    const KeyRegion* fill = region(in.drawing, "box#fill");
    ASSERT_TRUE(fill);
    EXPECT_EQ(fill->boundary, std::vector<std::string>{"box"});
    EXPECT_EQ(fill->color.r, 255);
    EXPECT_EQ(fill->color.a, 0.5);
    EXPECT_EQ(fill->winding, WindingRule::NonZero);
    const KeyStroke* ring = stroke(in.drawing, "ring");
    ASSERT_TRUE(ring);
    EXPECT_TRUE(ring->closed);
    for (const Sample& p : ring->points) EXPECT_NEAR(std::hypot(p.x - 110, p.y - 60), 20, 1e-9);
    EXPECT_EQ(ring->color.b, 255);
    const KeyStroke* wave = stroke(in.drawing, "wave");
    ASSERT_TRUE(wave);
    EXPECT_FALSE(wave->closed);
    EXPECT_EQ(wave->points.front().x, 30);
    EXPECT_EQ(wave->points.back().x, 160);
    EXPECT_GT(wave->points.size(), 8u);
    // Document order: the fill under its stroke, then the others.
    EXPECT_EQ(in.drawing.order, (std::vector<std::string>{"box#fill", "box", "ring", "wave"}));
    // The drawing builds into a valid VAC.
    EXPECT_TRUE(buildAnimation({in.drawing}).ok());
}

TEST(SvgImport, EveryPathCommandAbsoluteAndRelative) {
    SvgImportOptions o;
    o.tolerance = 0.01;
    SvgImport in = readSvgDrawing(
        R"SVG(<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 100 100">
  <path id="abs" stroke="black" fill="none" d="M0,0 L10,0 H20 V10 C20,20 30,20 30,10 S40,0 40,10 Q50,20 60,10 T80,10 A10,10 0 0,1 100,10"/>
  <path id="rel" stroke="black" fill="none" d="m0,0 l10,0 h10 v10 c0,10 10,10 10,0 s10,-10 10,0 q10,10 20,0 t20,0 a10,10 0 0 1 20,0"/>
  <path id="compact" stroke="black" fill="none" d="M1.5.5L-1-2e1 3e0,4 10 10z M50 50 60 50 60 60"/>
</svg>)SVG",
        o);
    ASSERT_TRUE(in.ok());
    EXPECT_TRUE(in.warnings.empty()) << formatSvgWarnings(in.warnings);
    const KeyStroke* a = stroke(in.drawing, "abs");
    const KeyStroke* r = stroke(in.drawing, "rel");
    ASSERT_TRUE(a && r);
    ASSERT_EQ(a->points.size(), r->points.size());
    for (std::size_t i = 0; i < a->points.size(); ++i) {
        EXPECT_NEAR(a->points[i].x, r->points[i].x, 1e-9);
        EXPECT_NEAR(a->points[i].y, r->points[i].y, 1e-9);
    }
    EXPECT_EQ(a->points.back().x, 100);
    EXPECT_EQ(a->points.back().y, 10);
    // The arc is the upper half of the circle of radius 10 around (90, 10), within tolerance.
    for (const Sample& p : a->points)
        if (p.x > 80) EXPECT_NEAR(std::hypot(p.x - 90, p.y - 10), 10, 1e-9);
    // Numbers run together ("1.5.5", "-1-2e1"), implicit lineto after moveto, subpaths.
    const KeyStroke* c = stroke(in.drawing, "compact");
    ASSERT_TRUE(c);
    EXPECT_TRUE(c->closed);
    ASSERT_EQ(c->points.size(), 4u);
    EXPECT_EQ(c->points[0].x, 1.5);
    EXPECT_EQ(c->points[0].y, 0.5);
    EXPECT_EQ(c->points[1].y, -20);
    EXPECT_EQ(c->points[2].x, 3);
    const KeyStroke* c1 = stroke(in.drawing, "compact#1");
    ASSERT_TRUE(c1);
    EXPECT_FALSE(c1->closed);
    EXPECT_EQ(c1->points.size(), 3u);
}

TEST(SvgImport, CurvesStayWithinTheTolerance) {
    for (double tol : {1.0, 0.1, 0.001}) {
        SvgImportOptions o;
        o.tolerance = tol;
        SvgImport in = readSvgDrawing(
            R"SVG(<svg xmlns="http://www.w3.org/2000/svg"><circle id="c" cx="0" cy="0" r="100" stroke="red"/></svg>)SVG",
            o);
        const KeyStroke* c = stroke(in.drawing, "c");
        ASSERT_TRUE(c);
        const auto& p = c->points;
        for (std::size_t i = 0; i < p.size(); ++i) {
            const Sample& q = p[(i + 1) % p.size()];
            EXPECT_NEAR(std::hypot(p[i].x, p[i].y), 100, 1e-9);
            double mx = (p[i].x + q.x) / 2, my = (p[i].y + q.y) / 2;  // the chord's farthest point
            EXPECT_LE(100 - std::hypot(mx, my), tol * (1 + 1e-9));
        }
        EXPECT_LT(p.size(), 4 * std::ceil(3.15 / std::acos(1 - tol / 100)));  // not far more points than needed
    }
}

TEST(SvgImport, ShapesAndNestedTransforms) {
    SvgImport in = readSvgDrawing(R"SVG(<svg xmlns="http://www.w3.org/2000/svg" width="400" height="300">
  <g transform="translate(100 50) scale(2)">
    <g transform="rotate(90)">
      <rect id="r" x="0" y="0" width="10" height="5" fill="#0f0"/>
    </g>
    <rect id="rr" x="0" y="0" width="20" height="10" rx="2" stroke="blue" stroke-width="0.5" fill="none"/>
    <line id="l" x1="0" y1="0" x2="10" y2="0" stroke="black" transform="skewY(45)"/>
    <polyline id="pl" points="0,0 10,0 10,10" stroke="black" fill="none" transform="matrix(1 0 0 1 5 5)"/>
    <polygon id="pg" points="0,0 10,0 10,10" fill="rgb(10%, 20%, 30%)"/>
    <ellipse id="e" cx="0" cy="0" rx="10" ry="5" fill="navy" transform="skewX(30)"/>
    <circle id="rc" cx="0" cy="0" r="3" fill="red" transform="rotate(45 10 10)"/>
  </g>
</svg>)SVG");
    ASSERT_TRUE(in.ok());
    EXPECT_TRUE(in.warnings.empty()) << formatSvgWarnings(in.warnings);
    ASSERT_TRUE(in.canvas);
    EXPECT_EQ(in.canvas->width, 400);
    // rect r: fill only, so an invisible boundary; (10, 0) rotated by 90 then scaled by 2, moved
    const KeyStroke* rb = stroke(in.drawing, "r#b0");
    ASSERT_TRUE(rb);
    EXPECT_EQ(rb->color.a, 0);
    EXPECT_EQ(rb->points[0].width, 0);
    EXPECT_NEAR(rb->points[1].x, 100, 1e-9);
    EXPECT_NEAR(rb->points[1].y, 70, 1e-9);
    EXPECT_EQ(region(in.drawing, "r#fill")->color.g, 255);
    const KeyStroke* rr = stroke(in.drawing, "rr");
    ASSERT_TRUE(rr);
    EXPECT_EQ(rr->points[0].width, 1);  // 0.5 scaled by 2
    for (const Sample& p : rr->points) {
        EXPECT_GE(p.x, 100 - 1e-9);
        EXPECT_LE(p.x, 140 + 1e-9);
    }
    const KeyStroke* l = stroke(in.drawing, "l");
    ASSERT_TRUE(l);
    EXPECT_NEAR(l->points[1].x, 120, 1e-9);  // (10, 0) -> skewY -> (10, 10) -> (120, 70)
    EXPECT_NEAR(l->points[1].y, 70, 1e-9);
    EXPECT_NEAR(stroke(in.drawing, "pl")->points[2].y, 80, 1e-9);
    EXPECT_NEAR(region(in.drawing, "pg#fill")->color.b, 76.5, 1e-9);
    EXPECT_EQ(region(in.drawing, "e#fill")->color.b, 128);
    const KeyStroke* rc = stroke(in.drawing, "rc#b0");
    ASSERT_TRUE(rc);
    double cx = 0, cy = 0;
    for (const Sample& p : rc->points)
        cx += p.x / static_cast<double>(rc->points.size()), cy += p.y / static_cast<double>(rc->points.size());
    // rotate(45 10 10) moves the centre (0, 0) to (10, 10 - 10·√2), then scale 2 and move.
    EXPECT_NEAR(cx, 120, 1e-6);
    EXPECT_NEAR(cy, 50 + 2 * (10 - 10 * std::sqrt(2.0)), 1e-6);
}

TEST(SvgImport, WhatVacCannotHoldIsWarnedNeverDropped) {
    SvgImport in =
        readSvgDrawing(R"SVG(<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink">
  <defs><linearGradient id="g"><stop offset="0" stop-color="red"/></linearGradient>
    <clipPath id="clip"><rect width="5" height="5"/></clipPath></defs>
  <style>path { fill: red; }</style>
  <rect id="grad" width="10" height="10" fill="url(#g)"/>
  <rect id="fallback" width="10" height="10" fill="url(#g) #00ff00"/>
  <text id="t" x="0" y="0">hello</text>
  <image id="img" xlink:href="a.png" width="5" height="5"/>
  <use id="u" xlink:href="#grad"/>
  <path id="dash" d="M0 0 L10 0" stroke="black" stroke-dasharray="2,1"/>
  <path id="filt" d="M0 0 L10 0" stroke="black" style="filter:url(#f)"/>
  <path id="clipped" d="M0 0 L10 0" stroke="black" clip-path="url(#clip)"/>
  <path id="broken" d="M0 0 L10 0 L 5" stroke="black"/>
  <path id="wide" d="M0 0 L10 0" stroke="black" stroke-width="2em"/>
  <blink id="what"/>
</svg>)SVG");
    ASSERT_TRUE(in.ok());
    std::string w = formatSvgWarnings(in.warnings);
    for (const char* s : {"<rect id=\"grad\">: fill 'url(#g)': gradients", "<rect id=\"fallback\">", "fallback colour",
                          "<text id=\"t\">", "<image id=\"img\">", "<use id=\"u\">", "<style>: <style> CSS",
                          "<path id=\"dash\">: dashes", "<path id=\"filt\">: filter",
                          "<path id=\"clipped\">: clip-path", "<path id=\"broken\">: path data: bad arguments of 'L'",
                          "<path id=\"wide\">: stroke-width", "unknown element <blink>"})
        EXPECT_NE(w.find(s), std::string::npos) << s << "\n" << w;
    EXPECT_EQ(region(in.drawing, "fallback#fill")->color.g, 255);
    EXPECT_FALSE(region(in.drawing, "grad#fill"));
    ASSERT_TRUE(stroke(in.drawing, "broken"));  // kept up to the error
    EXPECT_EQ(stroke(in.drawing, "broken")->points.size(), 2u);
    EXPECT_NE(w.find("line 13:"), std::string::npos) << w;  // warnings say where

    EXPECT_FALSE(readSvgDrawing("<svg><g></svg>").ok());
    EXPECT_NE(readSvgDrawing("<html/>").error.find("not <svg>"), std::string::npos);
}

TEST(SvgImport, HostileGeometryIsBoundedNotHung) {
    // Many huge curves at the finest tolerance would make billions of points.
    std::string d = "M0 0";
    for (int i = 0; i < 2000; ++i) d += " C1e12 -1e12 -1e12 1e12 0 0";
    SvgImportOptions o;
    o.tolerance = 1e-6;
    o.maxPoints = 20000;
    SvgImport in = readSvgDrawing("<svg xmlns='http://www.w3.org/2000/svg'><path id='p' stroke='red' fill='none' d='" +
                                      d + "'/><path id='q' stroke='red' fill='none' d='" + d + "'/></svg>",
                                  o);
    ASSERT_TRUE(in.ok());
    std::string w = formatSvgWarnings(in.warnings);
    EXPECT_NE(w.find("<path id=\"p\">: path data: more points than the reader's budget"), std::string::npos) << w;
    EXPECT_NE(w.find("<path id=\"q\">"), std::string::npos) << w;
    std::size_t points = 0;
    for (const KeyStroke& s : in.drawing.strokes) points += s.points.size();
    EXPECT_LE(points, o.maxPoints + 65536u);  // one cubic may overshoot by its own points
    // Transforms that overflow give points the builder rejects clearly.
    in = readSvgDrawing(
        "<svg xmlns='http://www.w3.org/2000/svg'><path id='big' stroke='red' "
        "transform='scale(1e200)' d='M0 0 L 1e200 1e200'/></svg>");
    AnimationResult r = buildAnimation({in.drawing});
    ASSERT_FALSE(r.ok());
    EXPECT_NE(formatAnimationErrors(r.errors).find("big: point 0 is not finite"), std::string::npos);
}

TEST(SvgImport, ASequenceOfFilesBuildsAnAnimationByIds) {
    std::string a = inkscape(R"SVG(<g id="layer1" inkscape:groupmode="layer">
      <path id="stroke1" style="fill:none;stroke:#000000;stroke-width:2" d="M 10,10 C 20,0 30,20 40,10"/>
      <circle id="dot" style="fill:#ff0000;stroke:none" cx="50" cy="50" r="10"/></g>)SVG");
    std::string b = inkscape(R"SVG(<g id="layer1" inkscape:groupmode="layer" transform="translate(5,0)">
      <path id="stroke1" style="fill:none;stroke:#000000;stroke-width:2" d="M 10,20 C 20,10 30,30 40,20"/>
      <path id="new" style="fill:none;stroke:#0000ff;stroke-width:1" d="M 0,0 L 30,30"/></g>)SVG");
    std::vector<KeyDrawing> keys;
    for (const std::string& text : {a, b}) {
        SvgImport in = readSvgDrawing(text);
        ASSERT_TRUE(in.ok());
        in.drawing.time = keys.empty() ? 0 : 12;
        keys.push_back(in.drawing);
    }
    AnimationResult r = buildAnimation(keys);
    ASSERT_TRUE(r.ok()) << formatAnimationErrors(r.errors);
    // stroke1 is moved, dot shrinks away with its fill, new grows.
    EXPECT_EQ(r.layer.inbetweenEdges.size(), 3u);
    EXPECT_EQ(r.layer.inbetweenFaces.size(), 1u);

    // The same through the tool.
    std::filesystem::path dir = std::filesystem::path(VAC_BINARY_DIR) / "tests" / "svg-import";
    std::filesystem::create_directories(dir);
    std::ofstream((dir / "a.svg").string()) << a;
    std::ofstream((dir / "b.svg").string()) << b;
    std::string out = (dir / "anim.vac").string(), log;
    EXPECT_EQ(test::run(test::tool("vac-svg") + " " + (dir / "a.svg").string() + " " + (dir / "b.svg").string() +
                            " --times 0,12 -o " + out,
                        &log),
              0)
        << log;
    EXPECT_EQ(test::run(test::tool("vac-validate") + " " + out, &log), 0) << log;
    EXPECT_EQ(test::run(test::tool("vac-svg") + " " + (dir / "a.svg").string() + " --times 0,1 -o " + out, &log), 2);
    EXPECT_NE(log.find("one time per file"), std::string::npos) << log;
}

double pointToPolygon(Vec2 p, const std::vector<Vec2>& ring) {
    double best = INFINITY;
    for (std::size_t i = 0; i < ring.size(); ++i) {
        Vec2 a = ring[i], b = ring[(i + 1) % ring.size()];
        double dx = b.x - a.x, dy = b.y - a.y, l2 = dx * dx + dy * dy;
        double u = l2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / l2, 0.0, 1.0) : 0.0;
        best = std::min(best, std::hypot(p.x - a.x - u * dx, p.y - a.y - u * dy));
    }
    return best;
}

// What vac-slice draws, read back in, is the same drawing: every filled area of the SVG (face
// rings, stroke outlines, caps) comes back as a region whose boundary is that area's outline
// within the tolerance plus the SVG's rounding.
TEST(SvgImport, SvgOutOfTheRendererReadsBackAsTheSameDrawing) {
    Diagnostics diags(DiagnosticsOptions{});
    std::size_t checked = 0;
    for (const char* file : {"conformance/valid/event-hole-appear.vac", "conformance/valid/key-cells.vac",
                             "conformance/valid/faces.vac", "conformance/valid/figure6.vac"}) {
        ReadResult rr = readDocumentFile(test::sourcePath(file), ReadOptions{}, diags);
        ASSERT_TRUE(rr.ok());
        for (double t : {0.0, 3.5, 10.0, 27.5}) {
            SliceResult sr = slice(rr.document, t);
            ASSERT_TRUE(sr.ok());
            const Document& s = sr.document;
            SvgOptions so;
            so.background = false;
            SvgImportOptions io;
            io.tolerance = 0.01;
            SvgImport in = readSvgDrawing(vac::test::svgOf(s, so), io);
            ASSERT_TRUE(in.ok());
            EXPECT_TRUE(in.warnings.empty()) << formatSvgWarnings(in.warnings);
            RenderOptions ro;
            ro.capSegments = 0;
            Frame f = frameAt(s, t, ro);
            // The areas the SVG fills, in order.
            struct Area {
                std::vector<std::vector<Vec2>> rings;
                Disc disc;
                bool isDisc = false;
            };
            std::vector<Area> areas;
            for (const Drawable& d : f.drawables) {
                if (d.kind == DrawableKind::Face) {
                    if (!d.face.rings.empty()) areas.push_back({d.face.rings, {}, false});
                    continue;
                }
                if (d.stroke.centreLine.empty()) continue;
                if (!d.stroke.outline.empty()) areas.push_back({d.stroke.outline, {}, false});
                for (const Disc& c : d.stroke.caps)
                    if (c.radius > 0) areas.push_back({{}, c, true});
            }
            ASSERT_EQ(in.drawing.regions.size(), areas.size()) << file << " t=" << t;
            checked += areas.size();
            const double tol = io.tolerance + 1e-3;  // flattening + 3 decimals in the SVG
            for (std::size_t k = 0; k < areas.size(); ++k) {
                const KeyRegion& r = in.drawing.regions[k];
                std::vector<const KeyStroke*> rings;
                for (const std::string& b : r.boundary) rings.push_back(stroke(in.drawing, b));
                if (areas[k].isDisc) {
                    ASSERT_EQ(rings.size(), 1u);
                    const Disc& c = areas[k].disc;
                    for (const Sample& p : rings[0]->points)
                        EXPECT_NEAR(std::hypot(p.x - c.centre.x, p.y - c.centre.y), c.radius, tol);
                    continue;
                }
                ASSERT_EQ(rings.size(), areas[k].rings.size()) << file << " t=" << t << " area " << k;
                for (std::size_t j = 0; j < rings.size(); ++j) {
                    for (const Sample& p : rings[j]->points)
                        EXPECT_LE(pointToPolygon({p.x, p.y}, areas[k].rings[j]), tol);
                    for (const Vec2& p : areas[k].rings[j]) {
                        std::vector<Vec2> back;
                        for (const Sample& q : rings[j]->points) back.push_back({q.x, q.y});
                        EXPECT_LE(pointToPolygon(p, back), tol);
                    }
                }
            }
        }
    }
    EXPECT_GT(checked, 50u);
}

}  // namespace
}  // namespace vac
