// SPDX-License-Identifier: MIT
// Kept content (spec 7.4, 10.4.4, 12.1): everything a 1.0 reader keeps comes back from
// XML -> XML and from XML -> binary -> XML, each kind of content on its own element.
#include <gtest/gtest.h>

#include "test_util.hpp"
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
    "  <x:tool name=\"t\">text inside <x:b>bold</x:b> &amp; a tail<!-- a comment --><?pi data?><![CDATA[<raw>]]></x:tool>\n"
    "  <playback start=\"0\" end=\"1\" fps=\"24\" x:pb=\"2\"/>\n"
    "  <canvas x=\"0\" y=\"0\" width=\"10\" height=\"10\" x:cv=\"3\"/>\n"
    "  <layer name=\"L\" x:layer=\"4\">\n"
    "    <background color=\"rgba(1,2,3,1)\" x:bg=\"5\"/>\n"
    "    <key-vertex id=\"1\" time=\"0\" position=\"0 0\" x:weight=\"6\"><x:note lang=\"en\">vertex note</x:note></key-vertex>\n"
    "    <key-vertex id=\"2\" time=\"0\" position=\"10 0\"/>\n"
    "    <key-open-edge id=\"3\" time=\"0\" start=\"1\" end=\"2\" curve=\"0,0,1 10,0,1\" x:e=\"7\">"
    "<x:deep><x:deeper a=\"1\">  spaced  </x:deeper></x:deep></key-open-edge>\n"
    "    <x:layer-ext>layer text</x:layer-ext>\n"
    "  </layer>\n"
    "  <x:after>after the layers</x:after>\n"
    "</vac>\n";

const char* const kMarkers[] = {
    "x:root=\"r&amp;1\"", "title &amp; more", "&#9;lf&#10;cr&#13; &lt;&gt;&quot; \xc3\xa9 \xf0\x9f\x99\x82", "value=\"\"",
    "text inside <x:b>bold</x:b> &amp; a tail", "x:pb=\"2\"", "x:cv=\"3\"", "x:layer=\"4\"", "x:bg=\"5\"",
    "x:weight=\"6\"", "<x:note lang=\"en\">vertex note</x:note>", "x:e=\"7\"", "<x:deeper a=\"1\">  spaced  </x:deeper>",
    "<x:layer-ext>layer text</x:layer-ext>", "<x:after>after the layers</x:after>", "<![CDATA[<raw>]]>",
};

}  // namespace

TEST(KeptContent, XmlToXmlKeepsEveryKind) {
    test::Parsed p = test::parseXml(kDocument);
    ASSERT_TRUE(p.result.ok()) << test::dump(p.diags);
    EXPECT_FALSE(p.diags.hasErrors()) << test::dump(p.diags);
    std::string xml = writeXml(p.result.document);
    for (const char* m : kMarkers) EXPECT_NE(xml.find(m), std::string::npos) << "lost: " << m << "\n" << xml;
    EXPECT_EQ(p.result.document.meta.size(), 2u);
    test::Parsed again = test::parseXml(xml);
    EXPECT_TRUE(again.result.document == p.result.document);
    EXPECT_EQ(writeXml(again.result.document), xml);
}

#if VAC_HAVE_BINARY
TEST(KeptContent, XmlToBinaryToXmlKeepsEveryKind) {
    test::Parsed p = test::parseXml(kDocument);
    ASSERT_TRUE(p.result.ok());
    const std::string xml = writeXml(p.result.document);
    for (bool compress : {false, true}) {
        std::string bin, error;
        ASSERT_TRUE(writeBinary(p.result.document, WriteOptions{Format::Binary, compress, -1}, bin).ok());
        Diagnostics d;
        ReadResult r = readBinary(bin, ReadOptions{}, d);
        ASSERT_TRUE(r.ok()) << test::dump(d);
        EXPECT_FALSE(d.hasErrors()) << test::dump(d);
        EXPECT_TRUE(r.document == p.result.document);
        std::string back = writeXml(r.document);
        EXPECT_EQ(back, xml);
        for (const char* m : kMarkers) EXPECT_NE(back.find(m), std::string::npos) << "lost through binary: " << m;
        // The same warnings in both encodings (none here: every extension has a prefix).
        EXPECT_EQ(d.count(Severity::Warning), p.diags.count(Severity::Warning)) << test::dump(d);
    }
}
#endif
