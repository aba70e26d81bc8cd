// SPDX-License-Identifier: MIT
// Kept content (spec 7.4, 10.4.4, 12.1): everything a 1.0 reader keeps comes back from
// XML -> XML and from XML -> binary -> XML, each kind of content on its own element.
#include <gtest/gtest.h>

#include "test_util.hpp"
#include "vac/builder.hpp"
#include "vac/io.hpp"
#include "vac/xml.hpp"
#if VAC_HAVE_BINARY
#include "vac/binary.hpp"
#endif

using namespace vac;

namespace {

// One place per kind of kept content, each with a marker the output must hold.
const char* const kDocument =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    "<vac version=\"1.0\" xmlns:x=\"urn:x\" x:root=\"r&amp;1\">\n"
    "  <meta key=\"title &amp; more\" value=\"tab&#9;lf&#10;cr&#13; &lt;&gt;&quot; \xc3\xa9 \xf0\x9f\x99\x82\"/>\n"
    "  <meta key=\"title &amp; more\" value=\"\"/>\n"
    "  <x:tool name=\"t\">text inside <x:b>bold</x:b> &amp; a tail<!-- a comment --><?pi "
    "data?><![CDATA[<raw>]]></x:tool>\n"
    "  <playback start=\"0\" end=\"1\" fps=\"24\" x:pb=\"2\"/>\n"
    "  <canvas x=\"0\" y=\"0\" width=\"10\" height=\"10\" x:cv=\"3\"/>\n"
    "  <layer name=\"L\" x:layer=\"4\">\n"
    "    <background color=\"rgba(1,2,3,1)\" x:bg=\"5\"/>\n"
    "    <key-vertex id=\"1\" time=\"0\" position=\"0 0\" x:weight=\"6\"><x:note lang=\"en\">vertex "
    "note</x:note></key-vertex>\n"
    "    <key-vertex id=\"2\" time=\"0\" position=\"10 0\"/>\n"
    "    <key-open-edge id=\"3\" time=\"0\" start=\"1\" end=\"2\" curve=\"0,0,1 10,0,1\" x:e=\"7\">"
    "<x:deep><x:deeper a=\"1\">  spaced  </x:deeper></x:deep></key-open-edge>\n"
    "    <x:layer-ext>layer text</x:layer-ext>\n"
    "  </layer>\n"
    "  <x:after>after the layers</x:after>\n"
    "</vac>\n";

const char* const kMarkers[] = {
    "x:root=\"r&amp;1\"",
    "title &amp; more",
    "&#9;lf&#10;cr&#13; &lt;&gt;&quot; \xc3\xa9 \xf0\x9f\x99\x82",
    "value=\"\"",
    "text inside <x:b>bold</x:b> &amp; a tail",
    "x:pb=\"2\"",
    "x:cv=\"3\"",
    "x:layer=\"4\"",
    "x:bg=\"5\"",
    "x:weight=\"6\"",
    "<x:note lang=\"en\">vertex note</x:note>",
    "x:e=\"7\"",
    "<x:deeper a=\"1\">  spaced  </x:deeper>",
    "<x:layer-ext>layer text</x:layer-ext>",
    "<x:after>after the layers</x:after>",
    "<![CDATA[<raw>]]>",
};

}  // namespace

TEST(KeptContent, XmlToXmlKeepsEveryKind) {
    test::Parsed p = test::parseXml(kDocument);
    ASSERT_TRUE(p.result.ok()) << test::dump(p.diags);
    EXPECT_FALSE(p.diags.hasErrors()) << test::dump(p.diags);
    std::string xml = vac::test::xmlOf(p.result.document);
    for (const char* m : kMarkers) EXPECT_NE(xml.find(m), std::string::npos) << "lost: " << m << "\n" << xml;
    EXPECT_EQ(p.result.document.meta.size(), 2u);
    test::Parsed again = test::parseXml(xml);
    EXPECT_TRUE(again.result.document == p.result.document);
    EXPECT_EQ(vac::test::xmlOf(again.result.document), xml);
}

#if VAC_HAVE_BINARY
TEST(KeptContent, XmlToBinaryToXmlKeepsEveryKind) {
    test::Parsed p = test::parseXml(kDocument);
    ASSERT_TRUE(p.result.ok());
    const std::string xml = vac::test::xmlOf(p.result.document);
    for (bool compress : {false, true}) {
        std::string bin, error;
        ASSERT_TRUE(writeBinary(p.result.document, WriteOptions{Format::Binary, compress, -1}, bin).ok());
        Diagnostics d;
        ReadResult r = readBinary(bin, ReadOptions{}, d);
        ASSERT_TRUE(r.ok()) << test::dump(d);
        EXPECT_FALSE(d.hasErrors()) << test::dump(d);
        EXPECT_TRUE(r.document == p.result.document);
        std::string back = vac::test::xmlOf(r.document);
        EXPECT_EQ(back, xml);
        for (const char* m : kMarkers) EXPECT_NE(back.find(m), std::string::npos) << "lost through binary: " << m;
        // The same warnings in both encodings (none here: every extension has a prefix).
        EXPECT_EQ(d.count(Severity::Warning), p.diags.count(Severity::Warning)) << test::dump(d);
    }
}
#endif

// Spec 7.11: kept content the XML writer could not write so that a reader reads it back equal
// is refused by every writer (before this, a name with a space or a cut element was written,
// and the XML reader then refused the file).
TEST(KeptContent, WritersRefuseKeptContentXmlCannotCarry) {
    struct Case {
        const char* what;
        ExtraAttribute attribute;
        std::string element;
    };
    const Case cases[] = {
        {"name with a space", {"x:a b", "1"}, ""},
        {"name starting with a digit", {"4x", "1"}, ""},
        {"name starting with a combining mark", {"\xcc\x80x", "1"}, ""},
        {"empty name", {"", "1"}, ""},
        {"a known attribute of the cell", {"position", "1 1"}, ""},
        {"an element cut short", {"x:a", "1"}, "<x:e>"},
        {"an undeclared entity", {"x:a", "1"}, "<x:e>&nbsp;</x:e>"},
        {"two elements", {"x:a", "1"}, "<x:e/><x:f/>"},
        {"a comment after the element", {"x:a", "1"}, "<x:e/><!-- c -->"},
        {"text, not an element", {"x:a", "1"}, "plain"},
    };
    for (const Case& c : cases) {
        Document doc;
        doc.layers.emplace_back();
        LayerBuilder b(doc, 0);
        b.keyVertex(0, {0, 0});
        Extras& x = doc.layers[0].keyVertices[0].extras;
        x.attributes.push_back(c.attribute);
        if (!c.element.empty()) x.elements.push_back(c.element);
        for (Format f : {Format::Xml, Format::Binary}) {
            std::string out;
            WriteOptions o;
            o.format = f;
            WriteResult w = encodeDocument(doc, o, out);
            if (f == Format::Binary && w.status == WriteStatus::Unsupported) continue;
            EXPECT_FALSE(w.ok()) << c.what << " written as " << formatName(f);
            EXPECT_TRUE(out.empty()) << c.what;
            EXPECT_TRUE(w.has(Code::UnwritableValue)) << c.what << ": " << w.message();
        }
    }
    // A valid name and element next to each other: written and read back equal.
    Document doc;
    doc.layers.emplace_back();
    LayerBuilder b(doc, 0);
    b.keyVertex(0, {0, 0});
    Extras& x = doc.layers[0].keyVertices[0].extras;
    x.attributes.push_back({"x:\xc3\xa9t\xc3\xa9", "1"});
    x.elements.push_back("<x:e a=\"1\">t&amp;<x:f/></x:e>");
    std::string xml;
    ASSERT_TRUE(encodeDocument(doc, WriteOptions{}, xml).ok());
    test::Parsed p = test::parseXml(xml);
    ASSERT_TRUE(p.result.ok()) << test::dump(p.diags);
    EXPECT_EQ(p.result.document.layers[0].keyVertices[0].extras.elements, x.elements);
}
