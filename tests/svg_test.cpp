// SPDX-License-Identifier: MIT
// SVG of slices (spec/evaluation.md 6.15) and vac-slice on every valid conformance file;
// the SVG files must render in a real renderer (rsvg-convert) without errors.
#include <gtest/gtest.h>

#include <filesystem>

#include "slice_times.hpp"
#include "test_util.hpp"
#include "vac/io.hpp"
#include "vac/slice.hpp"
#include "vac/svg.hpp"

namespace vac {
namespace {

Document load(const std::string& path) {
    Diagnostics d(DiagnosticsOptions{});
    ReadResult r = readDocumentFile(path, ReadOptions{}, d);
    EXPECT_TRUE(r.ok()) << path;
    return std::move(r.document);
}

std::size_t count(const std::string& s, const std::string& what) {
    std::size_t n = 0;
    for (auto at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
    return n;
}

TEST(Svg, DrawsFacesWithTheirWindingRuleAndStrokesWithCaps) {
    Document doc = load(test::sourcePath("conformance/valid/key-cells.vac"));
    std::string svg = vac::test::svgOf(slice(doc, 0).document);
    EXPECT_NE(svg.find("viewBox=\"0 0 400 300\""), std::string::npos);
    EXPECT_EQ(count(svg, "fill-rule=\"evenodd\""), 2u);                       // faces 20 and 22
    EXPECT_EQ(count(svg, "fill-rule=\"nonzero\" d="), 6u);                    // 5 open and 1 closed stroke outlines
    EXPECT_EQ(count(svg, "fill-opacity=\"0.5\" fill-rule=\"nonzero\""), 1u);  // face 21
    EXPECT_EQ(count(svg, "<circle"), 2u * 4);                                 // round caps of the 4 open edges
    EXPECT_NE(svg.find("fill=\"rgb(255,0,0)\""), std::string::npos);          // edge 3 is red
    // Depth order: face 20 is drawn before the edges on top of it.
    EXPECT_LT(svg.find("fill=\"rgb(190,230,255)\""), svg.find("<circle"));
}

TEST(Svg, ContactSheetHoldsEveryFrame) {
    Document doc = load(test::sourcePath("conformance/valid/event-edge-grow.vac"));
    DocumentEvaluator ev(doc);
    std::vector<SliceResult> s;
    for (double t : {0.0, 2.5, 5.0, 7.5, 10.0}) s.push_back(ev.slice(t));
    std::vector<ContactFrame> frames;
    for (std::size_t k = 0; k < s.size(); ++k) frames.push_back(ContactFrame{&s[k].document, 2.5 * k});
    std::string svg = vac::test::contactSheetOf(frames, 3);
    EXPECT_EQ(count(svg, "<svg x="), 5u);
    EXPECT_NE(svg.find("t = 7.5"), std::string::npos);
    EXPECT_NE(svg.find("viewBox=\"0 0 1240 662\""), std::string::npos);  // 3 columns, 2 rows
}

bool haveRsvg() { return test::run("rsvg-convert --version") == 0; }

TEST(VacSlice, WritesEveryFormatForEveryValidFileAndTheSvgRenders) {
    ASSERT_TRUE(haveRsvg()) << "rsvg-convert is needed (scripts/deps.sh installs librsvg2-bin)";
    namespace fs = std::filesystem;
    fs::path out = fs::path(VAC_BINARY_DIR) / "tests" / "vac-slice-out";
    fs::remove_all(out);
    fs::create_directories(out);
    std::string slicer = test::tool("vac-slice");
    std::size_t rendered = 0, expected = 0;
    for (const std::string& f : test::filesIn("conformance/valid", ".vac")) {
        std::string stem = fs::path(f).stem().string();
        Document doc = load(f);
        std::vector<double> k = test::documentKeyTimes(doc);
        ASSERT_FALSE(k.empty()) << f;
        double a = k.front(), b = k.back(), step = b > a ? (b - a) / 8 : 1;
        std::string range =
            test::timeName(a).substr(1) + ":" + test::timeName(b).substr(1) + ":" + test::timeName(step).substr(1);
        expected += (b > a ? 9 : 1) + 1;  // frames and the contact sheet
        std::string log;
        std::string frames = (out / (stem + "_%04d.svg")).string();
        ASSERT_EQ(test::run(slicer + " " + f + " --frames " + range + " -o " + frames, &log), 0) << log;
        std::string sheet = (out / (stem + "_sheet.svg")).string();
        ASSERT_EQ(test::run(slicer + " " + f + " --contact-sheet " + range + " -o " + sheet, &log), 0) << log;
        double mid = (a + b) / 2;
        for (const char* ext : {".vac", ".json", ".txt"}) {
            std::string o = (out / (stem + "_mid" + ext)).string();
            ASSERT_EQ(test::run(slicer + " " + f + " --time " + test::timeName(mid).substr(1) + " -o " + o, &log), 0)
                << log;
            EXPECT_GT(fs::file_size(o), 20u) << o;
        }
        // The .vac slice is itself valid.
        std::string vac = (out / (stem + "_mid.vac")).string();
        EXPECT_EQ(test::run(test::tool("vac-validate") + " -q " + vac, &log), 0) << log;
    }
    for (const auto& e : fs::directory_iterator(out)) {
        if (e.path().extension() != ".svg") continue;
        std::string log;
        std::string png = e.path().string() + ".png";
        EXPECT_EQ(test::run("rsvg-convert " + e.path().string() + " -o " + png, &log), 0) << e.path() << log;
        EXPECT_EQ(log, "") << e.path();  // no warnings either
        EXPECT_GT(fs::file_size(png), 100u);
        ++rendered;
    }
    EXPECT_EQ(rendered, expected);
}

TEST(VacSlice, ExitCodes) {
    std::string slicer = test::tool("vac-slice");
    std::string f = test::sourcePath("conformance/valid/key-cells.vac");
    std::string log;
    EXPECT_EQ(test::run(slicer, &log), 2) << log;
    EXPECT_EQ(test::run(slicer + " " + f, &log), 2) << log;  // no time
    EXPECT_EQ(test::run(slicer + " " + f + " --time x", &log), 2) << log;
    EXPECT_EQ(test::run(slicer + " " + f + " --frames 0:1 -o nopattern.svg", &log), 2) << log;
    EXPECT_EQ(test::run(slicer + " " + test::sourcePath("tests/data/not-xml.vac") + " --time 0", &log), 2) << log;
    EXPECT_EQ(test::run(slicer + " " + test::sourcePath("tests/data/unresolved.vac") + " --time 0", &log), 1) << log;
    EXPECT_EQ(test::run(slicer + " " + f + " --time 0", &log), 0) << log;
    EXPECT_NE(log.find("<key-face id=\"20\" time=\"0\""), std::string::npos);
    EXPECT_EQ(test::run(slicer + " --help", &log), 0);
    EXPECT_NE(log.find("usage: vac-slice"), std::string::npos);
}

}  // namespace
}  // namespace vac
