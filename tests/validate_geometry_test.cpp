// SPDX-License-Identifier: MIT
// Static geometry rules (spec/invariants.md 11.7) and the codes only reachable from code:
// EMPTY_CURVE, BAD_DEPTH_ORDER, IO_ERROR; the shared VPaint files validate with no error.
#include <gtest/gtest.h>

#include "validate_rules_util.hpp"
#include "vac/builder.hpp"
#include "vac/io.hpp"
#include "vac/validate.hpp"

using namespace vac;
using test::codes;
using test::codesOf;

namespace {

std::string edge(const char* curve, const char* p1 = "0 0", const char* p2 = "10 0") {
    return std::string("<key-vertex id=\"1\" time=\"0\" position=\"") + p1 +
           "\"/>\n<key-vertex id=\"2\" time=\"0\" position=\"" + p2 +
           "\"/>\n<key-open-edge id=\"3\" time=\"0\" start=\"1\" end=\"2\" curve=\"" + curve + "\"/>\n";
}

std::vector<std::string> withTolerance(const std::string& cells, double tolerance) {
    auto p = test::parseXml(test::layerXml(cells));
    ValidateOptions o;
    o.tolerance = tolerance;
    validate(p.result.document, o, p.diags);
    return test::codeNames(p.diags);
}

}  // namespace

TEST(ValidateGeometry, WidthsAndEnds) {
    EXPECT_EQ(codesOf(edge("0,0,1 10,0,1")), codes({}));
    EXPECT_EQ(codesOf(edge("0,0,0 10,0,0")), codes({}));
    EXPECT_EQ(codesOf(edge("0,0,1 5,0,-2 10,0,-1")), codes({"NEGATIVE_WIDTH"}));
    EXPECT_EQ(codesOf(edge("0,1,1 10,0,1")), codes({"EDGE_END_OFF_VERTEX"}));
    EXPECT_EQ(codesOf(edge("0,1,1 10,1,1")), codes({"EDGE_END_OFF_VERTEX"}));  // both ends: one line
    auto p = test::parseAndValidate(test::layerXml(edge("0,0,1 10,1,1")));
    ASSERT_EQ(p.diags.items().size(), 1u);
    EXPECT_EQ(p.diags.items()[0].cells, (std::vector<Id>{3, 2}));
}

TEST(ValidateGeometry, ToleranceIsRelativeBeyondOneUnit) {
    // Default 1e-3: within one unit of the origin absolute, beyond relative to the vertex.
    EXPECT_EQ(codesOf(edge("0.0009,0,1 10,0,1")), codes({}));
    EXPECT_EQ(codesOf(edge("0.0011,0,1 10,0,1")), codes({"EDGE_END_OFF_VERTEX"}));
    EXPECT_EQ(codesOf(edge("1000.9,0,1 2000,0,1", "1000 0", "2000 0")), codes({}));
    EXPECT_EQ(codesOf(edge("1002.1,0,1 2000,0,1", "1000 0", "2000 0")), codes({"EDGE_END_OFF_VERTEX"}));
    // Six significant digits of a position (VPaint) against a 15-digit sample end.
    EXPECT_EQ(codesOf(edge("374.31649999999,155.509,3 10,0,1", "374.316 155.509")), codes({}));
    EXPECT_EQ(withTolerance(edge("0.0009,0,1 10,0,1"), 0.0), codes({"EDGE_END_OFF_VERTEX"}));
    EXPECT_EQ(withTolerance(edge("0,0,1 10,0,1"), 0.0), codes({}));
    EXPECT_EQ(withTolerance(edge("0.9,0,1 10,0,1"), 1.0), codes({}));
}

TEST(ValidateGeometry, ClosedCurvesAndStartingPoints) {
    EXPECT_EQ(codesOf("<key-closed-edge id=\"1\" time=\"0\" curve=\"0,0,1 5,5,1 0,0,1\"/>\n"), codes({}));
    EXPECT_EQ(codesOf("<key-closed-edge id=\"1\" time=\"0\" curve=\"0,0,1\"/>\n"), codes({}));
    EXPECT_EQ(codesOf("<key-closed-edge id=\"1\" time=\"0\" curve=\"0,0,1 5,5,1 0,0.5,1\"/>\n"),
              codes({"CURVE_NOT_CLOSED"}));
    std::string ce =
        "<key-closed-edge id=\"1\" time=\"0\" curve=\"0,0,1 5,5,1 0,0,1\"/>\n"
        "<key-closed-edge id=\"2\" time=\"1\" curve=\"0,0,1 5,5,1 0,0,1\"/>\n";
    for (const char* s0 : {"0", "0.5", "0.999999"})
        EXPECT_EQ(codesOf(ce + "<key-face id=\"3\" time=\"0\" cycles=\"[1+]@" + s0 + "\"/>\n"), codes({})) << s0;
    for (const char* s0 : {"1", "-0.25", "7"})
        EXPECT_EQ(codesOf(ce + "<key-face id=\"3\" time=\"0\" cycles=\"[1+]@" + s0 + "\"/>\n"),
                  codes({"S0_OUT_OF_RANGE"}))
            << s0;
    EXPECT_EQ(codesOf(ce + "<inbetween-closed-edge id=\"3\" before=\"[1+]@1.5\" after=\"[2+]\"/>\n"),
              codes({"S0_OUT_OF_RANGE"}));
}

TEST(ValidateGeometry, NoGeometrySkipsTheBlock) {
    auto p = test::parseXml(test::layerXml(edge("0,5,-1 10,0,1")));
    ValidateOptions o;
    o.geometry = false;
    validate(p.result.document, o, p.diags);
    EXPECT_TRUE(p.diags.items().empty()) << test::dump(p.diags);
}

TEST(ValidateGeometry, CodesOnlyReachableFromCode) {
    Document doc;
    doc.layers.emplace_back();
    LayerBuilder b(doc.layers[0]);
    b.keyClosedEdge(0, {});
    Diagnostics d;
    validate(doc, ValidateOptions{}, d);
    EXPECT_EQ(test::codeNames(d), codes({"EMPTY_CURVE"}));

    doc.layers[0].order.push_back(doc.layers[0].order.front());  // a cell twice
    Diagnostics d2;
    validate(doc, ValidateOptions{}, d2);
    EXPECT_EQ(test::codeNames(d2), codes({"BAD_DEPTH_ORDER"}));

    Diagnostics d3;
    ReadResult r = readDocumentFile(std::string(VAC_BINARY_DIR) + "/no/such/file.vac", ReadOptions{}, d3);
    EXPECT_FALSE(r.ok());
    EXPECT_EQ(test::codeNames(d3), codes({"IO_ERROR"}));
}

TEST(ValidateGeometry, VPaintTorusFilesValidate) {
    for (const char* v : {"1.0", "1.6"}) {
        std::string path = std::string(VAC_SHARED_DIR) + "/data/vpaint/" + v + "/torus.vec";
        Diagnostics d;
        ReadResult r = readDocumentFile(path, ReadOptions{}, d);
        if (!r.ok())
            GTEST_SKIP() << "this build cannot read " << path << " (VPaint import not built)\n" << test::dump(d);
        validate(r.document, ValidateOptions{}, d, &r.sourceMap);
        EXPECT_FALSE(d.hasErrors()) << path << "\n" << test::dump(d);
        EXPECT_EQ(r.document.cellCount(), 49u);
    }
}
