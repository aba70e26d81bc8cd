// SPDX-License-Identifier: MIT
// The .vec importer reads XML as the .vac reader does (spec 7.1, A.2.1, A.2.6): what XML 1.0
// refuses is a fatal error at its line:column, and every well-formed extension VPaint files
// carry (non-ASCII names and text included) is kept and written back.
#include <gtest/gtest.h>

#include "vac/xml.hpp"
#include "vpaint_util.hpp"

using namespace vac;

namespace {

// A 1.6 file with one vertex; `vertexExtra` goes into the vertex's start tag, `children`
// inside the vertex element.
std::string vecWith(const std::string& vertexExtra, const std::string& children = "") {
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
           "<vec version=\"1.6\">\n"
           "  <playback framerange=\"0 10\" fps=\"24\"/>\n"
           "  <canvas position=\"0 0\" size=\"100 100\"/>\n"
           "  <layer><objects>\n"
           "    <vertex id=\"1\" position=\"0 0\"" +
           vertexExtra + (children.empty() ? "/>" : ">" + children + "</vertex>") +
           "\n  </objects></layer>\n"
           "</vec>\n";
}

const Diagnostic* firstFatal(const Diagnostics& d) {
    for (const Diagnostic& x : d.items())
        if (x.severity == Severity::Fatal) return &x;
    return nullptr;
}

const Extras& vertexExtras(const ReadResult& r) { return r.document.layers.at(0).keyVertices.at(0).extras; }

}  // namespace

TEST(VpaintWellFormed, NonAsciiKeptContentIsKeptAndRoundTrips) {
    const std::string text = vecWith(" caf\xC3\xA9=\"cr\xC3\xA8me\" x:\xE6\x97\xA5=\"1\"",
                                     "<note lang=\"\xC3\xA9\">na\xC3\xAFve \xE2\x82\xAC</note><\xC3\xA9t\xC3\xA9/>");
    test::VecParsed p = test::importVecText(text);
    ASSERT_TRUE(p.result.ok()) << test::dump(p.diags);
    const Extras& x = vertexExtras(p.result);
    ASSERT_EQ(x.attributes.size(), 2u) << test::dump(p.diags);
    EXPECT_EQ(x.attributes[0].name, "caf\xC3\xA9");
    EXPECT_EQ(x.attributes[0].value, "cr\xC3\xA8me");
    EXPECT_EQ(x.attributes[1].name, "x:\xE6\x97\xA5");
    ASSERT_EQ(x.elements.size(), 2u) << test::dump(p.diags);
    EXPECT_EQ(x.elements[0], "<note lang=\"\xC3\xA9\">na\xC3\xAFve \xE2\x82\xAC</note>");
    EXPECT_EQ(x.elements[1], "<\xC3\xA9t\xC3\xA9/>");
    // Every "(kept)" of the report is in the document.
    std::size_t kept = 0;
    for (const Diagnostic& d : p.diags.items())
        if ((d.code == Code::UnknownAttribute || d.code == Code::UnknownElement) &&
            d.message.find("(kept)") != std::string::npos)
            kept += d.count;  // repeats of a code on one cell are folded
    EXPECT_EQ(kept, 4u) << test::dump(p.diags);

    // .vec -> .vac XML -> read: the same extras.
    std::string xml;
    ASSERT_TRUE(writeXml(p.result.document, xml).ok());
    Diagnostics d2;
    ReadResult back = readXml(std::string_view(xml), ReadOptions{}, d2);
    ASSERT_TRUE(back.ok()) << test::dump(d2);
    EXPECT_EQ(vertexExtras(back).attributes, x.attributes);
    EXPECT_EQ(vertexExtras(back).elements, x.elements);

    // .vec -> .vec -> read: the same extras.
    std::string vec;
    VecWriteReport report;
    WriteResult w = writeVec(p.result.document, WriteOptions{}, vec, &report);
    ASSERT_TRUE(w.ok()) << w.message();
    test::VecParsed again = test::importVecText(vec);
    ASSERT_TRUE(again.result.ok()) << test::dump(again.diags);
    EXPECT_EQ(vertexExtras(again.result).attributes, x.attributes);
    EXPECT_EQ(vertexExtras(again.result).elements, x.elements);
}

TEST(VpaintWellFormed, WhatXmlRefusesIsFatalAtItsLineAndColumn) {
    struct Case {
        const char* what;
        std::string text;
        Code code;
        std::uint32_t line, column;
        const char* says;
    };
    // The vertex's start tag is on line 6; " id=..." puts the extra attribute at column 35.
    const Case cases[] = {
        {"undeclared entity", vecWith(" note=\"a&nbsp;b\""), Code::XmlSyntax, 6, 42, "undeclared entity '&nbsp;'"},
        {"reference to a control", vecWith(" note=\"&#1;\""), Code::XmlSyntax, 6, 41, "U+0001"},
        {"raw control", vecWith(" note=\"\x01\""), Code::XmlSyntax, 6, 41, "U+0001"},
        {"NUL byte", vecWith(std::string(" note=\"a") + '\0' + "\""), Code::XmlSyntax, 6, 42, "NUL byte"},
        {"malformed UTF-8 in a name", vecWith(" n\xF8\x88\x80\x80\x80te=\"1\""), Code::XmlSyntax, 6, 36,
         "malformed UTF-8"},
        {"name that is no XML name", vecWith(" \xC2\x80x=\"1\""), Code::XmlSyntax, 6, 35, "cannot start a name"},
        {"repeated attribute", vecWith(" id=\"2\""), Code::XmlSyntax, 6, 35, "'id' appears twice"},
        {"element name", vecWith("", "<1a/>"), Code::XmlSyntax, 6, 35, "'<' must begin a tag"},
        {"document type declaration", "<!DOCTYPE vec [<!ENTITY e \"x\">]>\n" + vecWith(""), Code::XmlDtd, 1, 1,
         ".vec documents have none"},
        {"other encoding", "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>" + vecWith("").substr(38),
         Code::XmlEncoding, 1, 31, "must be UTF-8"},
    };
    for (const Case& c : cases) {
        SCOPED_TRACE(c.what);
        test::VecParsed p = test::importVecText(c.text);
        EXPECT_FALSE(p.result.ok());
        EXPECT_EQ(p.result.status, ReadStatus::SyntaxError);
        const Diagnostic* f = firstFatal(p.diags);
        if (!f) {
            ADD_FAILURE() << "no fatal diagnostic:\n" << test::dump(p.diags);
            continue;
        }
        EXPECT_EQ(f->code, c.code) << f->message;
        EXPECT_EQ(f->location.line, c.line) << f->message;
        EXPECT_EQ(f->location.column, c.column) << f->message;
        EXPECT_NE(f->message.find(c.says), std::string::npos) << f->message;
        EXPECT_EQ(p.result.document.layers.size(), 0u);
    }
}
