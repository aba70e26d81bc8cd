// SPDX-License-Identifier: MIT
// Topology rules (spec/invariants.md 11.4): paths, cycles, animated vertices, the four end
// equations of open inbetween edges; cascade suppression and grouping.
#include <gtest/gtest.h>

#include "validate_rules_util.hpp"
#include "vac/validate.hpp"

using namespace vac;
using test::codes;
using test::codesOf;

namespace vac::test {
std::string replaceOnce(const std::string& text, const std::string& from, const std::string& to) {
    std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << "'" << from << "' not found";
    if (at == std::string::npos) return text;
    EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "'" << from << "' found twice";
    return text.substr(0, at) + to + text.substr(at + from.size());
}
}  // namespace vac::test

namespace {

// Vertices 1 (0,0), 2 (10,0), 3 (10,10) at t=0; edges 4: 1->2, 5: 2->3, 6: 3->1; closed edge 7.
const std::string kTriangle =
    "<key-vertex id=\"1\" time=\"0\" position=\"0 0\"/>\n"
    "<key-vertex id=\"2\" time=\"0\" position=\"10 0\"/>\n"
    "<key-vertex id=\"3\" time=\"0\" position=\"10 10\"/>\n"
    "<key-open-edge id=\"4\" time=\"0\" start=\"1\" end=\"2\" curve=\"0,0,1 10,0,1\"/>\n"
    "<key-open-edge id=\"5\" time=\"0\" start=\"2\" end=\"3\" curve=\"10,0,1 10,10,1\"/>\n"
    "<key-open-edge id=\"6\" time=\"0\" start=\"3\" end=\"1\" curve=\"10,10,1 0,0,1\"/>\n"
    "<key-closed-edge id=\"7\" time=\"0\" curve=\"0,0,1 5,5,1 0,0,1\"/>\n";

std::string face(const std::string& cycles) {
    return kTriangle + "<key-face id=\"9\" time=\"0\" cycles=\"" + cycles + "\"/>\n";
}

}  // namespace

TEST(ValidateTopology, ValidConformanceFilesReportNothing) {
    auto files = test::filesIn("conformance/valid", ".vac");
    ASSERT_GE(files.size(), 7u);
    for (const std::string& f : files) {
        auto p = test::parseAndValidate(test::readText(f));
        EXPECT_TRUE(p.diags.items().empty()) << f << "\n" << test::dump(p.diags);
    }
}

TEST(ValidateTopology, CycleKinds) {
    EXPECT_EQ(codesOf(face("[4+ 5+ 6+]")), codes({}));
    EXPECT_EQ(codesOf(face("[6- 5- 4-]")), codes({}));
    EXPECT_EQ(codesOf(face("[4+ 5+ 6+ 6- 5- 4-]")), codes({}));  // non-simple
    EXPECT_EQ(codesOf(face("[4+ 4-]")), codes({}));              // slit
    EXPECT_EQ(codesOf(face("[7+ 7+ 7+]")), codes({}));
    EXPECT_EQ(codesOf(face("[1]")), codes({}));
    EXPECT_EQ(codesOf(face("[7+ 7-]")), codes({"CYCLE_MIXED_HALFEDGES"}));
    EXPECT_EQ(codesOf(face("[7+ 4+]")), codes({"CYCLE_MIXED_HALFEDGES"}));
    EXPECT_EQ(codesOf(face("[4+ 7+]")), codes({"CYCLE_MIXED_HALFEDGES"}));
    EXPECT_EQ(codesOf(face("[4+ 5+]")), codes({"CYCLE_NOT_CHAINED"}));  // does not close
    EXPECT_EQ(codesOf(face("[4+ 6+ 5+]")), codes({"CYCLE_NOT_CHAINED"}));
}

TEST(ValidateTopology, PathsOfOpenInbetweenEdges) {
    std::string later =
        "<key-vertex id=\"10\" time=\"5\" position=\"0 0\"/>\n"
        "<inbetween-vertex id=\"12\" before=\"1\" after=\"10\"/>\n"
        "<inbetween-vertex id=\"13\" before=\"3\" after=\"10\"/>\n"
        "<inbetween-vertex id=\"14\" before=\"2\" after=\"10\"/>\n";
    auto edge = [&](const char* before, const char* end) {
        return codesOf(kTriangle + later + "<inbetween-open-edge id=\"20\" before=\"" + before +
                       "\" after=\"10\" start=\"12\" end=\"" + end + "\"/>\n");
    };
    EXPECT_EQ(edge("4+ 5+", "13"), codes({}));
    EXPECT_EQ(edge("4+", "14"), codes({}));
    EXPECT_EQ(edge("4+ 5+ 6+", "12"), codes({}));  // a path may come back to its start
    EXPECT_EQ(edge("4+ 6+", "12"), codes({"PATH_NOT_CHAINED"}));
    EXPECT_EQ(edge("4+ 7+", "12"), codes({"PATH_CLOSED_EDGE"}));
    EXPECT_EQ(edge("7+", "12"), codes({"PATH_CLOSED_EDGE"}));
}

TEST(ValidateTopology, AnimatedVerticesAndTheFourEquations) {
    // 1 (t0) -> 20 (t5) -> 21 (t10) and 2 (t0) -> 22 (t10); edge 4 at t0, edge 23 at t10.
    std::string base = kTriangle +
                       "<key-vertex id=\"20\" time=\"5\" position=\"0 5\"/>\n"
                       "<key-vertex id=\"21\" time=\"10\" position=\"0 10\"/>\n"
                       "<key-vertex id=\"22\" time=\"10\" position=\"10 10\"/>\n"
                       "<key-open-edge id=\"23\" time=\"10\" start=\"21\" end=\"22\" curve=\"0,10,1 10,10,1\"/>\n"
                       "<inbetween-vertex id=\"30\" before=\"1\" after=\"20\"/>\n"
                       "<inbetween-vertex id=\"31\" before=\"20\" after=\"21\"/>\n"
                       "<inbetween-vertex id=\"32\" before=\"2\" after=\"22\"/>\n"
                       "<inbetween-vertex id=\"33\" before=\"1\" after=\"22\"/>\n"
                       "<inbetween-vertex id=\"34\" before=\"3\" after=\"21\"/>\n";
    auto edge = [&](const char* before, const char* after, const char* start, const char* end) {
        return codesOf(base + "<inbetween-open-edge id=\"40\" before=\"" + before + "\" after=\"" + after +
                       "\" start=\"" + start + "\" end=\"" + end + "\"/>\n");
    };
    EXPECT_EQ(edge("4+", "23+", "30 31", "32"), codes({}));
    EXPECT_EQ(edge("4-", "23-", "32", "30 31"), codes({}));
    EXPECT_EQ(edge("4+", "23+", "", "32"), codes({"EMPTY_ANIMATED_VERTEX"}));
    EXPECT_EQ(edge("4+", "23+", "31 30", "32"), codes({"ANIMATED_VERTEX_NOT_CHAINED"}));
    // Each of the four equations on its own.
    EXPECT_EQ(edge("4+", "23+", "34 ", "32"), codes({"ANIMATED_VERTEX_MISMATCH"}));    // v_start(before)
    EXPECT_EQ(edge("4+", "23+", "33", "32"), codes({"ANIMATED_VERTEX_MISMATCH"}));     // v_start(after)
    EXPECT_EQ(edge("4+", "23+", "30 31", "34"), codes({"ANIMATED_VERTEX_MISMATCH"}));  // both ends of end
    EXPECT_EQ(edge("4+", "23+", "30 31", "33"), codes({"ANIMATED_VERTEX_MISMATCH"}));  // v_end(before)
    auto p = test::parseAndValidate(test::layerXml(
        base + "<inbetween-open-edge id=\"40\" before=\"4+\" after=\"23+\" start=\"33\" end=\"32\"/>\n"));
    ASSERT_EQ(p.diags.items().size(), 1u);
    EXPECT_EQ(p.diags.items()[0].cells, (std::vector<Id>{40, 22, 21}));
    EXPECT_EQ(p.diags.items()[0].time, 10.0);
}

TEST(ValidateTopology, ABrokenBoundaryIsNotBlamedAgain) {
    // Edge 4's end does not resolve: the faces using it and the inbetween edge are not blamed.
    std::string cells = test::replaceOnce(face("[4+ 5+ 6+]"), "start=\"1\" end=\"2\"", "start=\"1\" end=\"99\"") +
                        "<key-face id=\"10\" time=\"0\" cycles=\"[4+ 6+]\"/>\n";
    auto p = test::parseAndValidate(test::layerXml(cells));
    ASSERT_EQ(test::codeNames(p.diags), codes({"UNRESOLVED_REFERENCE"})) << test::dump(p.diags);
    EXPECT_EQ(p.diags.items()[0].cells.front(), 4u);
    // Edge 4's end vertex at another time: the edge is blamed, the face is not.
    std::string late =
        test::replaceOnce(face("[4+ 5+ 6+]"), "<key-vertex id=\"2\" time=\"0\"", "<key-vertex id=\"2\" time=\"1\"");
    auto q = test::parseAndValidate(test::layerXml(late));
    for (const Diagnostic& d : q.diags.items()) EXPECT_NE(d.cells.front(), 9u) << test::dump(q.diags);
    EXPECT_TRUE(test::hasCode(q.diags, Code::EdgeVertexTime));
}

TEST(ValidateTopology, TwentyErrorsOfOneKindInOneCellFoldIntoOneLine) {
    std::string cycles;
    for (int i = 0; i < 20; ++i) cycles += "[4+ 5+] ";
    auto p = test::parseAndValidate(test::layerXml(face(cycles)));
    ASSERT_EQ(p.diags.items().size(), 1u) << test::dump(p.diags);
    EXPECT_EQ(p.diags.items()[0].code, Code::CycleNotChained);
    EXPECT_EQ(p.diags.items()[0].count, 20u);
    EXPECT_EQ(p.diags.items()[0].cells.front(), 9u);
    EXPECT_EQ(p.diags.count(Severity::Error), 20u);

    // The same through vac-validate's text output: one line with the count.
    std::string path = std::string(VAC_BINARY_DIR) + "/tests/twenty-errors.vac";
    {
        FILE* f = std::fopen(path.c_str(), "wb");
        ASSERT_NE(f, nullptr);
        std::string text = test::layerXml(face(cycles));
        std::fwrite(text.data(), 1, text.size(), f);
        std::fclose(f);
    }
    std::string out;
    EXPECT_EQ(test::run(test::tool("vac-validate") + " " + path, &out), 1);
    std::size_t lines = 0;
    for (char c : out) lines += c == '\n';
    EXPECT_EQ(lines, 2u) << out;  // the grouped issue and the summary
    EXPECT_NE(out.find("CYCLE_NOT_CHAINED"), std::string::npos) << out;
    EXPECT_NE(out.find("[x20]"), std::string::npos) << out;
}

TEST(ValidateTopology, SuppressionReachesEveryCellBuiltOnABrokenOne) {
    // Inbetween vertex 12 is broken (t1 = t2); the open edge using it and the face whose
    // animated cycle uses that edge are not blamed; only 12 is.
    std::string cells =
        "<key-vertex id=\"1\" time=\"0\" position=\"0 0\"/>\n"
        "<key-vertex id=\"2\" time=\"0\" position=\"10 0\"/>\n"
        "<key-vertex id=\"3\" time=\"10\" position=\"0 10\"/>\n"
        "<key-vertex id=\"4\" time=\"10\" position=\"10 10\"/>\n"
        "<key-vertex id=\"5\" time=\"0\" position=\"0 10\"/>\n"
        "<key-open-edge id=\"6\" time=\"0\" start=\"1\" end=\"2\" curve=\"0,0,1 10,0,1\"/>\n"
        "<key-open-edge id=\"7\" time=\"10\" start=\"3\" end=\"4\" curve=\"0,10,1 10,10,1\"/>\n"
        "<inbetween-vertex id=\"12\" before=\"1\" after=\"5\"/>\n"
        "<inbetween-vertex id=\"13\" before=\"2\" after=\"4\"/>\n"
        "<inbetween-open-edge id=\"14\" before=\"6+\" after=\"7+\" start=\"12\" end=\"13\"/>\n"
        "<key-face id=\"15\" time=\"0\" cycles=\"[6+ 6-]\"/>\n<key-face id=\"16\" time=\"10\" cycles=\"[7+ 7-]\"/>\n"
        "<inbetween-face id=\"17\" before=\"15\" after=\"16\" cycles=\"[1:(12,4,2,_,_) 2:(14+,1,3,_,_) 3:(13,2,4,_,_) "
        "4:(14-,3,1,_,_)]\"/>\n";
    auto p = test::parseAndValidate(test::layerXml(cells));
    ASSERT_EQ(test::codeNames(p.diags), codes({"TIME_ORDER"})) << test::dump(p.diags);
    EXPECT_EQ(p.diags.items()[0].cells.front(), 12u);
    // Fixed, the same document is valid.
    auto q = test::parseAndValidate(
        test::layerXml(test::replaceOnce(cells, "before=\"1\" after=\"5\"", "before=\"1\" after=\"3\"")));
    EXPECT_TRUE(q.diags.items().empty()) << test::dump(q.diags);
}
