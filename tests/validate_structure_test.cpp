// SPDX-License-Identifier: MIT
// The validator's structural rules (spec 3.2, 3.8, 3.10) and its framework: locations,
// grouping, overrides and limits on the number of issues.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "test_util.hpp"
#include "vac/builder.hpp"
#include "vac/validate.hpp"

using namespace vac;

namespace {

std::string wrap(const std::string& cells) { return "<vac version=\"1.0\">\n<layer>\n" + cells + "</layer>\n</vac>\n"; }

}  // namespace

TEST(ValidateStructure, ValidConformanceFilesHaveNoErrors) {
    for (const std::string& f : test::filesIn("conformance/valid", ".vac")) {
        auto p = test::parseAndValidate(test::readText(f));
        EXPECT_TRUE(p.result.ok()) << f;
        EXPECT_FALSE(p.diags.hasErrors()) << f << "\n" << test::dump(p.diags);
    }
}

TEST(ValidateStructure, UnresolvedAndWrongTypeReferences) {
    auto p =
        test::parseAndValidate(wrap("<key-vertex id=\"1\" time=\"0\" position=\"0 0\"/>\n"
                                    "<key-open-edge id=\"2\" time=\"0\" start=\"1\" end=\"5\" curve=\"0,0,1\"/>\n"
                                    "<inbetween-vertex id=\"3\" before=\"1\" after=\"2\"/>\n"));
    ASSERT_EQ(test::codeNames(p.diags), (std::vector<std::string>{"UNRESOLVED_REFERENCE", "WRONG_CELL_TYPE"}));
    const Diagnostic& d = p.diags.items()[0];
    EXPECT_EQ(d.cells, (std::vector<Id>{2, 5}));
    EXPECT_EQ(d.location.line, 4u);
    EXPECT_EQ(d.location.column, 1u);
    EXPECT_EQ(p.diags.items()[1].cells, (std::vector<Id>{3, 2}));
}

TEST(ValidateStructure, DuplicateIdsAndNodeLabels) {
    auto p = test::parseAndValidate(
        wrap("<key-vertex id=\"1\" time=\"0\" position=\"0 0\"/>\n"
             "<key-vertex id=\"1\" time=\"1\" position=\"0 0\"/>\n"
             "<inbetween-face id=\"4\" cycles=\"[1:(1,1,1,_,_) 1:(1,1,1,_,_) 2:(1,1,9,_,_)]\"/>\n"));
    EXPECT_EQ(test::codeNames(p.diags),
              (std::vector<std::string>{"DUPLICATE_ID", "DUPLICATE_NODE_LABEL", "UNRESOLVED_NODE_LABEL"}));
    EXPECT_EQ(p.diags.items()[0].location.line, 4u);  // the second use is blamed
}

// Every repeat of an earlier node's label, and every null label, is one DUPLICATE_NODE_LABEL;
// every link to a label no node has is one UNRESOLVED_NODE_LABEL (spec 3.8).
TEST(ValidateStructure, EveryRepeatedLabelAndDanglingLinkCounts) {
    Document doc;
    doc.layers.emplace_back();
    LayerBuilder b(doc.layers.back());
    Id v = b.keyVertex(0, {0, 0});
    AnimatedCycle cycle;
    for (NodeLabel label : {3u, 1u, 3u, 3u, kNullLabel, 1u, 2u})
        cycle.nodes.push_back(AnimatedCycleNode{label, v, Orientation::None, 1, label == 2u ? 7u : 3u, kNullLabel, 9u});
    b.inbetweenFace({}, {}, {cycle});
    Diagnostics d(DiagnosticsOptions{});
    validate(doc, ValidateOptions{}, d);
    std::uint64_t duplicates = 0, dangling = 0;
    for (const Diagnostic& x : d.items()) {
        if (x.code == Code::DuplicateNodeLabel) duplicates += x.count;
        if (x.code == Code::UnresolvedNodeLabel) dangling += x.count;
    }
    EXPECT_EQ(duplicates, 4u) << test::dump(d);  // 3, 3, null, 1 after their first use
    EXPECT_EQ(dangling, 8u) << test::dump(d);    // after = 9 on every node, next = 7 once
}

TEST(ValidateStructure, GroupsRepeatedIssuesOfOneCell) {
    std::string cycles = "[";
    for (int i = 0; i < 20; ++i) cycles += std::to_string(100 + i) + "+ ";
    cycles += "]";
    auto p = test::parseAndValidate(wrap("<key-face id=\"7\" time=\"0\" cycles=\"" + cycles + "\"/>\n"));
    ASSERT_EQ(p.diags.items().size(), 1u) << test::dump(p.diags);
    EXPECT_EQ(p.diags.items()[0].count, 20u);
    EXPECT_EQ(p.diags.count(Severity::Error), 20u);
}

TEST(ValidateStructure, OverridesIgnoreAndMaxIssues) {
    DiagnosticsOptions o;
    o.maxIssues = 2;
    o.overrides.push_back({Code::WrongCellType, Severity::Warning});
    o.ignore.push_back(Code::DuplicateId);
    Diagnostics d(o);
    Document doc;
    doc.layers.emplace_back();
    LayerBuilder b(doc.layers[0]);
    Id v = b.keyVertex(0, {0, 0});
    b.add(KeyVertex{v, 0, {}, {}, {}});  // duplicate id: ignored
    b.inbetweenVertex(v, 99);            // unresolved
    b.inbetweenVertex(50, v);            // unresolved
    Id e = b.keyOpenEdge(0, v, v, {{0, 0, 1}});
    b.inbetweenVertex(e, v);  // wrong type -> warning, but dropped past maxIssues
    ValidateSummary s = validate(doc, ValidateOptions{}, d);
    EXPECT_EQ(s.errors, 2u);
    EXPECT_EQ(s.warnings, 1u);
    EXPECT_EQ(d.items().size(), 2u);
    EXPECT_TRUE(d.truncated());
    EXPECT_FALSE(d.has(Code::DuplicateId));
}

TEST(ValidateStructure, BuiltDocumentsWithBadNumbersAndDepthOrder) {
    Document doc;
    doc.layers.emplace_back();
    LayerBuilder b(doc.layers[0]);
    b.keyVertex(std::numeric_limits<double>::quiet_NaN(), {0, 0});
    b.keyClosedEdge(0, {{0, 0, std::numeric_limits<double>::infinity()}});
    b.keyVertex(0, {0, 0}, Color{300, 0, 0, 1});
    Diagnostics d;
    validate(doc, ValidateOptions{}, d);
    EXPECT_EQ(test::codeNames(d),
              (std::vector<std::string>{"NON_FINITE_NUMBER", "COLOR_OUT_OF_RANGE", "NON_FINITE_NUMBER"}));

    doc.layers[0].order.push_back(CellRef{CellKind::KeyFace, 3});
    Diagnostics d2;
    validate(doc, ValidateOptions{}, d2);
    EXPECT_EQ(test::codeNames(d2), (std::vector<std::string>{"BAD_DEPTH_ORDER"}));
}

// Document-level values (playback, canvas): the reader reports a bad one with its location,
// and the validator, given the reader's source map, does not report it again; a document
// built in memory (no source map) is checked by the validator.
TEST(ValidateStructure, DocumentValuesReportedOnce) {
    auto p = test::parseAndValidate(
        "<vac version=\"1.0\">\n<playback start=\"0\" end=\"1\" fps=\"-24\"/>\n"
        "<canvas x=\"0\" y=\"0\" width=\"-1\" height=\"5\"/>\n<layer/>\n</vac>\n");
    ASSERT_EQ(test::codeNames(p.diags), (std::vector<std::string>{"BAD_VALUE", "BAD_VALUE"})) << test::dump(p.diags);
    EXPECT_EQ(p.diags.items()[0].location.line, 2u);
    EXPECT_EQ(p.diags.items()[1].location.line, 3u);

    Diagnostics d;
    validate(p.result.document, ValidateOptions{}, d);
    EXPECT_EQ(test::codeNames(d), (std::vector<std::string>{"BAD_VALUE", "BAD_VALUE"})) << test::dump(d);
}
