// SPDX-License-Identifier: MIT
// The XML reader: values, syntaxes, and exact diagnostic positions (spec 7).
#include <gtest/gtest.h>

#include <filesystem>

#include "same_read.hpp"
#include "test_util.hpp"
#include "vac/xml.hpp"
#include "xml/read_pieces.hpp"

using namespace vac;
using vac::test::parseXml;

namespace {

std::string wrap(const std::string& cells) {
    return "<?xml version=\"1.0\"?>\n<vac version=\"1.0\">\n<layer>\n" + cells + "</layer>\n</vac>\n";
}

}  // namespace

TEST(XmlReader, ReadsEveryCellType) {
    auto p = parseXml(test::readText(test::sourcePath("conformance/valid/inbetween-cells.vac")));
    ASSERT_TRUE(p.result.ok()) << test::dump(p.diags);
    EXPECT_FALSE(p.diags.hasErrors()) << test::dump(p.diags);
    const Layer& l = p.result.document.layers.at(0);
    EXPECT_EQ(l.keyVertices.size(), 4u);
    EXPECT_EQ(l.keyEdges.size(), 4u);
    EXPECT_EQ(l.keyFaces.size(), 2u);
    EXPECT_EQ(l.inbetweenVertices.size(), 2u);
    EXPECT_EQ(l.inbetweenEdges.size(), 2u);
    EXPECT_EQ(l.inbetweenFaces.size(), 1u);
    EXPECT_EQ(l.order.size(), 15u);
    // Depth order is document order: the inbetween face comes first (at the back).
    EXPECT_EQ(l.order.front().kind, CellKind::InbetweenFace);
    const InbetweenEdge& closed = l.inbetweenEdges[1];
    EXPECT_TRUE(closed.closed);
    EXPECT_EQ(closed.afterCycle.s0, 0.25);
    ASSERT_EQ(closed.afterCycle.halfedges.size(), 1u);
    EXPECT_EQ(closed.afterCycle.halfedges[0].edge, 11u);
    const InbetweenFace& f = l.inbetweenFaces[0];
    ASSERT_EQ(f.cycles.size(), 1u);
    ASSERT_EQ(f.cycles[0].nodes.size(), 1u);
    EXPECT_EQ(f.cycles[0].nodes[0].cell, 12u);
    EXPECT_EQ(f.cycles[0].nodes[0].orientation, Orientation::Forward);
    EXPECT_EQ(f.cycles[0].nodes[0].before, kNullLabel);
    ASSERT_TRUE(p.result.document.playback);
    EXPECT_EQ(p.result.document.playback->mode, PlayMode::Loop);
    EXPECT_EQ(p.result.document.playback->fps, 12.0);
}

TEST(XmlReader, ParsesCompactSyntaxes) {
    auto p =
        parseXml(wrap("<key-face id=\"1\" time=\"2.5\" cycles=\"[3+ 4-]@0.5 [7] [9+ 9+]\" winding=\"positive\" "
                      "color=\"rgba(10,20.5,30,0.25)\"/>\n"
                      "<inbetween-open-edge id=\"2\" before=\"12\" after=\" 5+  6- \" start=\"44 57\" end=\"60\"/>\n"));
    ASSERT_TRUE(p.result.ok());
    const Layer& l = p.result.document.layers[0];
    const KeyFace& f = l.keyFaces.at(0);
    EXPECT_EQ(f.time, 2.5);
    ASSERT_EQ(f.cycles.size(), 3u);
    EXPECT_EQ(f.cycles[0].halfedges.size(), 2u);
    EXPECT_FALSE(f.cycles[0].halfedges[1].forward);
    EXPECT_EQ(f.cycles[0].s0, 0.5);
    EXPECT_TRUE(f.cycles[1].isVertex());
    EXPECT_EQ(f.cycles[1].vertex, 7u);
    EXPECT_EQ(f.cycles[2].halfedges.size(), 2u);
    EXPECT_EQ(f.winding, WindingRule::Positive);
    EXPECT_EQ(f.color.g, 20.5);
    EXPECT_EQ(f.color.a, 0.25);
    const InbetweenEdge& e = l.inbetweenEdges.at(0);
    EXPECT_FALSE(e.closed);
    EXPECT_TRUE(e.beforePath.isVertex());
    EXPECT_EQ(e.beforePath.vertex, 12u);
    ASSERT_EQ(e.afterPath.halfedges.size(), 2u);
    EXPECT_EQ(e.start.vertices, (std::vector<Id>{44, 57}));
    EXPECT_EQ(e.end.vertices, (std::vector<Id>{60}));
}

TEST(XmlReader, ReportsSyntaxErrorWithLineAndColumn) {
    auto p = parseXml("<?xml version=\"1.0\"?>\n<vac version=\"1.0\">\n  <layer>\n    <key-vertex id=\"1\"\n</vac>\n");
    EXPECT_EQ(p.result.status, ReadStatus::SyntaxError);
    ASSERT_EQ(p.diags.items().size(), 1u);
    const Diagnostic& d = p.diags.items()[0];
    EXPECT_EQ(d.code, Code::XmlSyntax);
    EXPECT_EQ(d.severity, Severity::Fatal);
    EXPECT_EQ(d.location.line, 5u);
}

TEST(XmlReader, PointsAtTheBadNumberInsideACurve) {
    auto p = parseXml(wrap("<key-closed-edge id=\"4\" time=\"0\" curve=\"0,0,1 1,x,1 0,0,1\"/>\n"));
    ASSERT_TRUE(p.result.ok());
    ASSERT_EQ(p.diags.items().size(), 1u) << test::dump(p.diags);
    const Diagnostic& d = p.diags.items()[0];
    EXPECT_EQ(d.code, Code::BadNumber);
    EXPECT_EQ(d.location.line, 4u);
    EXPECT_EQ(d.location.column, 49u);  // the x
    EXPECT_EQ(d.cells, (std::vector<Id>{4}));
    EXPECT_NE(d.location.path.find("key-closed-edge[@id=4]/@curve"), std::string::npos);
}

TEST(XmlReader, RejectsNumbersOutsideTheGrammar) {
    for (const char* bad : {"1.", ".5", "+1", "0x10", "inf", "nan", "1e", "1,5", "--1", " "}) {
        auto p = parseXml(wrap(std::string("<key-vertex id=\"1\" time=\"") + bad + "\" position=\"0 0\"/>\n"));
        ASSERT_TRUE(p.result.ok());
        EXPECT_TRUE(p.diags.hasErrors()) << "accepted time=\"" << bad << "\"";
    }
    auto p = parseXml(wrap("<key-vertex id=\"1\" time=\"1e999\" position=\"0 0\"/>\n"));
    EXPECT_TRUE(test::hasCode(p.diags, Code::NonFiniteNumber));
    auto q = parseXml(wrap("<key-vertex id=\"1\" time=\"-1e-400\" position=\"1E+2 -0.5e-3\"/>\n"));
    EXPECT_FALSE(q.diags.hasErrors()) << test::dump(q.diags);
    const KeyVertex& v = q.result.document.layers[0].keyVertices.at(0);
    EXPECT_TRUE(sameBits(v.time, -0.0));
    EXPECT_EQ(v.position.x, 100.0);
    EXPECT_EQ(v.position.y, -0.0005);
}

TEST(XmlReader, ReportsMissingAttributesAndBadIds) {
    auto p =
        parseXml(wrap("<key-open-edge id=\"3\" time=\"0\" start=\"1\" curve=\"0,0,1\"/>\n"
                      "<key-vertex id=\"-2\" time=\"0\" position=\"0 0\"/>\n"
                      "<key-vertex id=\"2147483648\" time=\"0\" position=\"0 0\"/>\n"));
    EXPECT_EQ(test::codeNames(p.diags), (std::vector<std::string>{"MISSING_ATTRIBUTE", "BAD_ID", "BAD_ID"}));
    EXPECT_EQ(p.diags.items()[0].location.line, 4u);
    // Cells without a readable id are not added: nothing could refer to them.
    EXPECT_EQ(p.result.document.layers[0].cellCount(), 1u);
}

TEST(XmlReader, KeepsUnknownContentAndWarns) {
    auto p =
        parseXml(wrap("<key-vertex id=\"1\" time=\"0\" position=\"0 0\" mood=\"happy\" x:tag=\"7\">"
                      "<note lang=\"en\">hi</note></key-vertex>\n<frobnicator/>\n"));
    ASSERT_TRUE(p.result.ok());
    EXPECT_FALSE(p.diags.hasErrors()) << test::dump(p.diags);
    // mood and <note> and <frobnicator> are warned about; the prefixed x:tag is an extension.
    EXPECT_EQ(test::codeNames(p.diags),
              (std::vector<std::string>{"UNKNOWN_ATTRIBUTE", "UNKNOWN_ELEMENT", "UNKNOWN_ELEMENT"}));
    const Layer& l = p.result.document.layers[0];
    const Extras& e = l.keyVertices.at(0).extras;
    ASSERT_EQ(e.attributes.size(), 2u);
    EXPECT_EQ(e.attributes[1].name, "x:tag");
    ASSERT_EQ(e.elements.size(), 1u);
    EXPECT_EQ(e.elements[0], "<note lang=\"en\">hi</note>");
    ASSERT_EQ(l.extras.elements.size(), 1u);
}

TEST(XmlReader, VersionHandling) {
    auto newer = parseXml(
        "<vac version=\"1.7\"><layer><key-vertex id=\"1\" time=\"0\" position=\"0 0\" future=\"1\"/></layer></vac>");
    ASSERT_TRUE(newer.result.ok());
    EXPECT_EQ(newer.result.document.versionMinor, 7u);
    EXPECT_FALSE(newer.diags.hasErrors());
    ASSERT_EQ(newer.diags.items().size(), 2u);
    EXPECT_EQ(newer.diags.items()[0].code, Code::NewerMinorVersion);
    EXPECT_EQ(newer.diags.items()[1].severity, Severity::Info);  // unknown content is expected

    auto major = parseXml("<vac version=\"2.0\"/>");
    EXPECT_EQ(major.result.status, ReadStatus::UnsupportedVersion);
    EXPECT_TRUE(test::hasCode(major.diags, Code::UnsupportedVersion));
    auto none = parseXml("<vac/>");
    EXPECT_EQ(none.result.status, ReadStatus::UnsupportedVersion);
    EXPECT_TRUE(test::hasCode(none.diags, Code::BadVersion));
    auto garbage = parseXml("<vac version=\"one\"/>");
    EXPECT_TRUE(test::hasCode(garbage.diags, Code::BadVersion));
    // 7.3: each part is 0..65535, leading zeros allowed.
    auto largest = parseXml("<vac version=\"0001.65535\"/>");
    ASSERT_TRUE(largest.result.ok());
    EXPECT_EQ(largest.result.document.versionMinor, 65535u);
    EXPECT_TRUE(test::hasCode(parseXml("<vac version=\"1.65536\"/>").diags, Code::BadVersion));
    EXPECT_TRUE(test::hasCode(parseXml("<vac version=\"65536.0\"/>").diags, Code::BadVersion));
}

TEST(XmlReader, RejectsWrongRootEmptyAndBinaryInput) {
    EXPECT_EQ(parseXml("<svg/>").result.status, ReadStatus::NotVac);
    EXPECT_EQ(parseXml("").result.status, ReadStatus::SyntaxError);
    EXPECT_EQ(parseXml(std::string("<vac\0version", 12)).result.status, ReadStatus::SyntaxError);
    EXPECT_EQ(parseXml("\xFF\xFE<\0v\0").result.status, ReadStatus::SyntaxError);
    EXPECT_EQ(parseXml("just text").result.status, ReadStatus::SyntaxError);
}

TEST(XmlReader, ElementOrderAndText) {
    auto p = parseXml(
        "<vac version=\"1.0\"><layer/><canvas x=\"0\" y=\"0\" width=\"1\" height=\"1\"/>"
        "<playback start=\"0\" end=\"1\" fps=\"24\"/><layer>stray text<key-vertex id=\"1\" time=\"0\" position=\"0 "
        "0\"/>"
        "<background/></layer></vac>");
    EXPECT_EQ(test::codeNames(p.diags),
              (std::vector<std::string>{"ELEMENT_ORDER", "ELEMENT_ORDER", "UNEXPECTED_TEXT", "ELEMENT_ORDER"}));
}

TEST(XmlReader, ColorsAndStrings) {
    auto p =
        parseXml(wrap("<key-vertex id=\"1\" time=\"0\" position=\"0 0\" color=\"rgba(256,0,0,1)\"/>\n"
                      "<key-vertex id=\"2\" time=\"0\" position=\"0 0\" color=\"rgb(1,2,3)\"/>\n"));
    EXPECT_EQ(test::codeNames(p.diags), (std::vector<std::string>{"COLOR_OUT_OF_RANGE", "BAD_VALUE"}));
    // A string XML cannot carry is not well-formed XML (spec 7.1), reported before any value.
    auto q = parseXml("<vac version=\"1.0\"><meta key=\"k\" value=\"a&#1;b\"/><layer name=\"\xC3\x28\"/></vac>");
    EXPECT_EQ(test::codeNames(q.diags), (std::vector<std::string>{"XML_SYNTAX"}));
}

TEST(XmlReader, EnforcesLimits) {
    ReadOptions opt;
    opt.limits.maxSamplesPerCurve = 2;
    Diagnostics d;
    auto r =
        readXml(std::string_view(wrap("<key-closed-edge id=\"1\" time=\"0\" curve=\"0,0,1 1,1,1 0,0,1\"/>\n")), opt, d);
    EXPECT_EQ(r.status, ReadStatus::LimitExceeded);
    EXPECT_TRUE(test::hasCode(d, Code::LimitSamples));

    ReadOptions o2;
    o2.limits.maxCells = 1;
    Diagnostics d2;
    auto r2 = readXml(
        std::string_view(wrap(
            "<key-vertex id=\"1\" time=\"0\" position=\"0 0\"/><key-vertex id=\"2\" time=\"0\" position=\"0 0\"/>")),
        o2, d2);
    EXPECT_EQ(r2.status, ReadStatus::LimitExceeded);
    EXPECT_TRUE(test::hasCode(d2, Code::LimitCells));

    ReadOptions o3;
    o3.limits.maxBytes = 10;
    Diagnostics d3;
    EXPECT_EQ(readXml(std::string_view(wrap("")), o3, d3).status, ReadStatus::LimitExceeded);

    ReadOptions o4;
    o4.limits.maxDepth = 5;
    Diagnostics d4;
    auto r4 = readXml(std::string_view(wrap("<x:a><x:b><x:c><x:d/></x:c></x:b></x:a>")), o4, d4);
    EXPECT_TRUE(test::hasCode(d4, Code::LimitDepth));
    (void)r4;
}

// A repeated attribute name makes the XML not well-formed (spec 7.1), wherever it is: the
// children of <layer> are checked as they are read, everything else before.
TEST(XmlReader, RepeatedAttributesAreFatalEverywhere) {
    struct Case {
        const char* what;
        std::string text;
        unsigned line;
    };
    const std::string ok = "<key-vertex id=\"1\" time=\"0\" position=\"0 0\"/>\n";
    const Case cases[] = {
        {"known cell attribute", wrap(ok + "<key-vertex id=\"2\" time=\"0\" position=\"0 0\" time=\"1\"/>\n"), 5},
        {"unknown cell attribute", wrap(ok + "<key-vertex id=\"2\" u=\"1\" time=\"0\" position=\"0 0\" u=\"2\"/>\n"),
         5},
        {"element inside a cell",
         wrap(ok + "<key-vertex id=\"2\" time=\"0\" position=\"0 0\"><x:e a=\"1\" a=\"2\"/></key-vertex>\n"), 5},
        {"background",
         "<?xml version=\"1.0\"?>\n<vac version=\"1.0\">\n<layer>\n<background color=\"red\" "
         "color=\"blue\"/>\n</layer>\n</vac>\n",
         4},
        {"unknown element in a layer", wrap(ok + "<u b=\"1\" b=\"1\"/>\n"), 5},
        {"layer", "<?xml version=\"1.0\"?>\n<vac version=\"1.0\">\n<layer name=\"a\" name=\"b\">\n</layer>\n</vac>\n",
         3},
        {"playback",
         "<?xml version=\"1.0\"?>\n<vac version=\"1.0\">\n<playback start=\"0\" end=\"1\" fps=\"24\" "
         "fps=\"12\"/>\n</vac>\n",
         3},
    };
    for (const Case& c : cases) {
        auto p = parseXml(c.text);
        EXPECT_EQ(p.result.status, ReadStatus::SyntaxError) << c.what;
        EXPECT_TRUE(p.result.document.layers.empty()) << c.what << ": nothing of a malformed file is kept";
        ASSERT_FALSE(p.diags.items().empty()) << c.what;
        const Diagnostic& d = p.diags.items().back();
        EXPECT_EQ(d.code, Code::XmlSyntax) << c.what;
        EXPECT_EQ(d.severity, Severity::Fatal) << c.what;
        EXPECT_EQ(d.location.line, c.line) << c.what;
        EXPECT_NE(d.message.find("appears twice"), std::string::npos) << c.what << ": " << d.message;
    }
    // Many attributes on one element: checked once, not pairwise.
    std::string attrs;
    for (int i = 0; i < 200; ++i) attrs += " u" + std::to_string(i) + "=\"\"";
    auto p = parseXml(wrap("<key-vertex id=\"2\" time=\"0\" position=\"0 0\"" + attrs + " u7=\"x\"/>\n"));
    EXPECT_EQ(p.result.status, ReadStatus::SyntaxError);
    EXPECT_NE(p.diags.items().back().message.find("'u7' appears twice"), std::string::npos)
        << p.diags.items().back().message;
}

// The layers' content is parsed in pieces (src/xml/read_pieces.hpp): whatever the piece size,
// even one child per piece, every file of the project reads exactly as when the whole
// document is parsed at once (status, document, source map, every diagnostic).
TEST(XmlReader, EveryPieceSizeReadsAsTheWholeDocument) {
    std::size_t files = 0, cut = 0;
    auto check = [&](const std::string& bytes, const std::string& name) {
        auto read = [&](std::size_t pieceBytes, Diagnostics& d) {
            return xml::readXmlInPieces(std::vector<char>(bytes.begin(), bytes.end()), ReadOptions{}, d, pieceBytes);
        };
        Diagnostics whole;
        ReadResult w = read(0, whole);
        ++files;
        for (const Layer& l : w.document.layers) cut += l.order.size() > 1;
        for (std::size_t pieceBytes : {std::size_t(1), std::size_t(5), std::size_t(64), xml::kPieceBytes}) {
            Diagnostics d;
            ReadResult r = read(pieceBytes, d);
            EXPECT_TRUE(fuzz::sameRead(r, d, w, whole)) << name << ", pieces of " << pieceBytes << " bytes";
        }
    };
    for (const char* dir : {"conformance", "tests/data", "fuzz/regressions/xml", "fuzz/regressions/xml_differential"}) {
        std::error_code ec;
        for (auto it = std::filesystem::recursive_directory_iterator(test::sourcePath(dir), ec);
             !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
            if (it->is_regular_file() && it->file_size() <= (std::uintmax_t(1) << 20))
                check(test::readText(it->path().string()), it->path().string());
    }
    // What a cut must respect: text after a layer's last child, a U+FEFF after a child (where a
    // piece would start), markup other than elements between cells, unknown elements and
    // empty layers.
    const std::string v = "<key-vertex id=\"1\" time=\"0\" position=\"0 0\"/>";
    const std::string w = "<key-vertex id=\"2\" time=\"0\" position=\"1 1\"/>";
    for (const std::string& content :
         {v + w + "x", v + w + " x ", v + "\xEF\xBB\xBF" + w, v + w + "\xEF\xBB\xBF", v + "<!-- c -->" + w + "<?pi x?>",
          v + "<![CDATA[ ]]>" + w + "<![CDATA[t]]>", v + "<x:a><b/>t</x:a>" + w, v + "t" + w, "\xEF\xBB\xBF" + v + w})
        check("<vac version=\"1.0\"><layer/><layer>" + content + "</layer><layer>" + w + "</layer></vac>", content);
    EXPECT_GT(files, 1000u);
    EXPECT_GT(cut, 50u);  // layers of several cells, so cut into several pieces
}
