// SPDX-License-Identifier: MIT
// The XML reader is an XML 1.0 processor (spec 7.1): every document of the hand-written
// corpus fuzz/regressions/xml_differential/ is read as its name says (nwf-*: XML_SYNTAX,
// wf-*: read, refused-*: XML_DTD or XML_ENCODING), with line, column and byte offset; and the
// exact codes, positions and messages of the main classes.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "test_util.hpp"
#include "vac/xml.hpp"

using namespace vac;
using vac::test::parseXml;

namespace {

const Diagnostic* fatal(const Diagnostics& d) {
    for (const Diagnostic& x : d.items())
        if (x.severity == Severity::Fatal) return &x;
    return nullptr;
}

std::vector<std::string> corpus() {
    std::vector<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(test::sourcePath("fuzz/regressions/xml_differential")))
        if (e.is_regular_file()) files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    return files;
}

bool startsWith(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

}  // namespace

TEST(XmlWellFormed, EveryCorpusDocumentIsReadAsItsNameSays) {
    auto files = corpus();
    ASSERT_GE(files.size(), 400u);
    for (const std::string& path : files) {
        std::string name = std::filesystem::path(path).filename().string();
        auto p = parseXml(test::readText(path));
        const Diagnostic* f = fatal(p.diags);
        std::string code = f ? codeInfo(f->code).name : "";
        if (startsWith(name, "nwf-")) {
            EXPECT_EQ(code, "XML_SYNTAX") << name << "\n" << test::dump(p.diags);
            if (!f) continue;
            EXPECT_EQ(p.result.status, ReadStatus::SyntaxError) << name;
            EXPECT_NE(f->location.offset, kNoOffset) << name;
            EXPECT_GT(f->location.line, 0u) << name;
            EXPECT_GT(f->location.column, 0u) << name;
            EXPECT_TRUE(p.result.document.layers.empty()) << name << ": nothing of the document is kept";
        } else if (startsWith(name, "refused-")) {
            EXPECT_TRUE(code == "XML_DTD" || code == "XML_ENCODING") << name << "\n" << test::dump(p.diags);
        } else {
            ASSERT_TRUE(startsWith(name, "wf-")) << name;
            EXPECT_TRUE(code != "XML_SYNTAX" && code != "XML_DTD" && code != "XML_ENCODING") << name << "\n"
                                                                                             << test::dump(p.diags);
        }
    }
}

TEST(XmlWellFormed, TruncatedInputSaysWhereItEndsAndWhatIsOpen) {
    std::string text = "<?xml version=\"1.0\"?>\n<vac version=\"1.0\">\n  <layer>\n    <key-vertex id=\"1\" time=\"0\"";
    auto p = parseXml(text);
    const Diagnostic* f = fatal(p.diags);
    ASSERT_TRUE(f) << test::dump(p.diags);
    EXPECT_EQ(f->code, Code::XmlSyntax);
    EXPECT_EQ(f->location.offset, text.size());
    EXPECT_EQ(f->location.line, 4u);
    EXPECT_NE(f->message.find("ends too early"), std::string::npos) << f->message;
    EXPECT_NE(f->message.find("<key-vertex>"), std::string::npos) << f->message;
    EXPECT_NE(f->message.find("<layer> is still open (opened at line 3, column 3)"), std::string::npos) << f->message;
}

TEST(XmlWellFormed, ReferencesToWhatXmlForbidsAreSyntaxErrorsAtTheAmpersand) {
    struct Case {
        const char* ref;
        const char* says;
    };
    const Case cases[] = {{"&#0;", "U+0000"},
                          {"&#x1;", "U+0001"},
                          {"&#xD800;", "U+D800"},
                          {"&#xFFFE;", "U+FFFE"},
                          {"&#x110000;", "no Unicode character"},
                          {"&nbsp;", "undeclared entity '&nbsp;'"},
                          {"&AMP;", "undeclared entity '&AMP;'"}};
    for (const Case& c : cases) {
        std::string text = "<vac version=\"1.0\"><layer name=\"a" + std::string(c.ref) + "b\"/></vac>";
        auto p = parseXml(text);
        const Diagnostic* f = fatal(p.diags);
        ASSERT_TRUE(f) << c.ref << "\n" << test::dump(p.diags);
        EXPECT_EQ(f->code, Code::XmlSyntax) << c.ref;
        EXPECT_EQ(f->location.offset, text.find('&')) << c.ref;
        EXPECT_EQ(f->location.line, 1u);
        EXPECT_EQ(f->location.column, text.find('&') + 1) << c.ref;
        EXPECT_NE(f->message.find(c.says), std::string::npos) << f->message;
    }
}

TEST(XmlWellFormed, PermittedReferencesKeepTheirCharacters) {
    auto p = parseXml("<vac version=\"1.0\"><layer name=\"&lt;&#x10FFFF;&#9;&#xE000;&#65;\"/></vac>");
    ASSERT_TRUE(p.result.ok()) << test::dump(p.diags);
    EXPECT_EQ(p.result.document.layers.at(0).name,
              "<\xF4\x8F\xBF\xBF\t\xEE\x80\x80"
              "A");
}

TEST(XmlWellFormed, MalformedUtf8IsASyntaxErrorAtItsFirstByte) {
    for (std::string bad : {"\xC0\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80", "\xE2\x82", "\x80", "\xEF\xBF\xBE"}) {
        std::string text = "<vac version=\"1.0\"><layer name=\"ab" + bad + "\"/></vac>";
        auto p = parseXml(text);
        const Diagnostic* f = fatal(p.diags);
        ASSERT_TRUE(f) << test::dump(p.diags);
        EXPECT_EQ(f->code, Code::XmlSyntax);
        EXPECT_EQ(f->location.offset, text.find("ab") + 2);
    }
}

TEST(XmlWellFormed, ForbiddenBytesAnywhereAreSyntaxErrors) {
    for (std::string where : {"<layer name=\"#\"/>", "<layer>#</layer>", "<!--#-->", "<?pi #?>",
                              "<ext:x xmlns:ext=\"u\"><![CDATA[#]]></ext:x>"})
        for (char c : {'\0', '\x01', '\x0C', '\x1F'}) {
            std::string body = where;
            body[body.find('#')] = c;
            std::string text = "<vac version=\"1.0\">" + body + "</vac>";
            auto p = parseXml(text);
            const Diagnostic* f = fatal(p.diags);
            ASSERT_TRUE(f) << where << " " << int(c);
            EXPECT_EQ(f->code, Code::XmlSyntax);
            EXPECT_EQ(f->location.offset, 19 + where.find('#')) << where << " " << int(c);
        }
}

TEST(XmlWellFormed, DocumentTypeDeclarationsAreRefusedWithTheirOwnCode) {
    // An entity declared in the internal subset is never expanded nor read as text.
    auto p = parseXml(
        "<?xml version=\"1.0\"?>\n<!DOCTYPE vac [<!ENTITY e \"x\">]>\n<vac version=\"1.0\"><layer "
        "name=\"&e;\"/></vac>");
    const Diagnostic* f = fatal(p.diags);
    ASSERT_TRUE(f) << test::dump(p.diags);
    EXPECT_EQ(f->code, Code::XmlDtd);
    EXPECT_EQ(f->location.line, 2u);
    EXPECT_EQ(f->location.column, 1u);
    EXPECT_EQ(p.result.status, ReadStatus::SyntaxError);
    EXPECT_TRUE(p.result.document.layers.empty());
}

TEST(XmlWellFormed, EncodingsOtherThanUtf8AreRefusedNamingTheEncoding) {
    struct Case {
        std::string text;
        const char* says;
    };
    const Case cases[] = {
        {"<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?><vac version=\"1.0\"/>", "'ISO-8859-1'"},
        {"<?xml version=\"1.0\" encoding=\"UTF-16\"?><vac version=\"1.0\"/>", "'UTF-16'"},
        {"\xEF\xBB\xBF<?xml version=\"1.0\" encoding=\"latin1\"?><vac version=\"1.0\"/>", "'latin1'"},
        {std::string("\xFF\xFE<\0v\0", 6), "UTF-16 (little-endian)"},
        {std::string("\xFE\xFF\0<\0v", 6), "UTF-16 (big-endian)"},
        {std::string("<\0?\0x\0", 6), "UTF-16 (little-endian)"},
        {std::string("\0\0\xFE\xFF\0\0\0<", 8), "UTF-32 (big-endian)"},
    };
    for (const Case& c : cases) {
        auto p = parseXml(c.text);
        const Diagnostic* f = fatal(p.diags);
        ASSERT_TRUE(f) << c.says;
        EXPECT_EQ(f->code, Code::XmlEncoding) << c.says << "\n" << test::dump(p.diags);
        EXPECT_NE(f->message.find(c.says), std::string::npos) << f->message;
    }
    for (const char* ok : {"UTF-8", "utf-8", "Utf-8"}) {
        auto p = parseXml(std::string("<?xml version=\"1.0\" encoding=\"") + ok + "\"?><vac version=\"1.0\"/>");
        EXPECT_TRUE(p.result.ok()) << ok << "\n" << test::dump(p.diags);
    }
}

TEST(XmlWellFormed, RepeatedAttributesAreFoundBeforeAnythingIsRead) {
    // A cell with a bad number before the repeated attribute: only the syntax error is reported.
    auto p = parseXml(
        "<vac version=\"1.0\"><layer><key-vertex id=\"1\" time=\"x\" position=\"0 0\"/>"
        "<key-vertex id=\"2\" time=\"0\" time=\"1\" position=\"0 0\"/></layer></vac>");
    ASSERT_EQ(test::codeNames(p.diags), std::vector<std::string>{"XML_SYNTAX"}) << test::dump(p.diags);
    EXPECT_NE(p.diags.items()[0].message.find("attribute 'time' appears twice"), std::string::npos);
}
