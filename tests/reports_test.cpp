// SPDX-License-Identifier: MIT
// What reports say (spec 9): the verdict counts the reader's errors (9.5.1), one location
// path syntax for readers and validator (9.2.1), report text always UTF-8 (9.6), and input
// that is not a .vac at all gets NOT_VAC (7.1.1).
#include <gtest/gtest.h>

#include <regex>

#include "test_util.hpp"
#include "vac/io.hpp"
#include "vac/report.hpp"
#include "vac/validate.hpp"
#if VAC_HAVE_BINARY
#include "vac/binary.hpp"
#endif

using namespace vac;

namespace {

const std::string kHeader = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";

std::string layerOf(const std::string& cells) {
    return kHeader + "<vac version=\"1.0\">\n<layer>\n" + cells + "\n</layer>\n</vac>\n";
}

ReadResult readAny(const std::string& bytes, Diagnostics& d, Format* f = nullptr) {
    return readDocument(std::vector<char>(bytes.begin(), bytes.end()), ReadOptions{}, d, f);
}

// Spec 9.2.1, as a regular expression.
const std::regex kPath(R"(^(/[^/\[\]@]+(\[[0-9]+\])?(\[@id=[^/\]]*\])?)+(/@[^/\[\]@]+)?$)");

bool isUtf8(const std::string& s) {
    for (std::size_t i = 0; i < s.size();) {
        auto c = static_cast<unsigned char>(s[i]);
        std::size_t n = c < 0x80                 ? 1
                        : c >= 0xC2 && c <= 0xDF ? 2
                        : c >= 0xE0 && c <= 0xEF ? 3
                        : c >= 0xF0 && c <= 0xF4 ? 4
                                                 : 0;
        if (n == 0 || i + n > s.size()) return false;
        for (std::size_t k = 1; k < n; ++k)
            if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return false;
        if (n == 3 && c == 0xE0 && static_cast<unsigned char>(s[i + 1]) < 0xA0) return false;
        if (n == 3 && c == 0xED && static_cast<unsigned char>(s[i + 1]) > 0x9F) return false;
        if (n == 4 && c == 0xF0 && static_cast<unsigned char>(s[i + 1]) < 0x90) return false;
        if (n == 4 && c == 0xF4 && static_cast<unsigned char>(s[i + 1]) > 0x8F) return false;
        i += n;
    }
    return true;
}

}  // namespace

// 9.5.1: a document the reader reported an error in is not valid, even when the validator
// finds nothing more (here the malformed time is read as its default and the cell is fine).
TEST(ValidateSummary, CountsTheReadersErrors) {
    Diagnostics d;
    ReadResult r = readAny(layerOf("<key-vertex id=\"1\" time=\"0x10\" position=\"0 0\"/>"), d);
    ASSERT_TRUE(r.ok());
    ASSERT_TRUE(d.hasErrors()) << test::dump(d);
    ValidateSummary s = validate(r.document, ValidateOptions{}, d, &r.sourceMap);
    EXPECT_FALSE(s.valid());
    EXPECT_EQ(s.errors, 1u);
    EXPECT_EQ(s.readerErrors, 1u);
    // A cell dropped by the reader (unreadable id) leaves a document the validator finds fine.
    Diagnostics d2;
    ReadResult r2 = readAny(layerOf("<key-vertex id=\"x\" time=\"0\" position=\"0 0\"/>"), d2);
    ASSERT_TRUE(r2.ok());
    EXPECT_FALSE(validate(r2.document, ValidateOptions{}, d2, &r2.sourceMap).valid());
    // A clean document is valid; its warnings are counted, not held against it.
    Diagnostics d3;
    ReadResult r3 = readAny(layerOf("<key-vertex id=\"1\" time=\"0\" position=\"0 0\" odd=\"1\"/>"), d3);
    ValidateSummary s3 = validate(r3.document, ValidateOptions{}, d3, &r3.sourceMap);
    EXPECT_TRUE(s3.valid());
    EXPECT_EQ(s3.warnings, 1u);
}

TEST(ValidateSummary, TheSummaryLineSaysInvalid) {
    std::string path = std::string(VAC_BINARY_DIR) + "/tests/reports-bad-number.vac";
    {
        FILE* f = std::fopen(path.c_str(), "wb");
        ASSERT_NE(f, nullptr);
        std::string text = layerOf("<key-vertex id=\"1\" time=\"0x10\" position=\"0 0\"/>");
        std::fwrite(text.data(), 1, text.size(), f);
        std::fclose(f);
    }
    std::string out;
    EXPECT_EQ(test::run(test::tool("vac-validate") + " --quiet " + path, &out), 1);
    EXPECT_NE(out.find(": invalid (1 error, 0 warnings, 1 cells)"), std::string::npos) << out;
}

// 9.2.1: the reader and the validator name a cell with the same path.
TEST(LocationPath, ReaderAndValidatorAgreeOnACell) {
    test::Parsed p = test::parseAndValidate(
        layerOf("<key-vertex id=\"1\" time=\"0\" position=\"0 0\"/>\n"
                "<key-open-edge id=\"3\" time=\"0\" start=\"1\" end=\"9\" curve=\"0,0,1 10,0,1\" odd=\"1\"/>"));
    std::string reader, validator;
    for (const Diagnostic& x : p.diags.items()) {
        EXPECT_TRUE(std::regex_match(x.location.path, kPath)) << x.location.path;
        if (x.code == Code::UnknownAttribute) reader = x.location.path;
        if (x.code == Code::UnresolvedReference) validator = x.location.path;
    }
    EXPECT_EQ(reader, "/vac/layer[0]/key-open-edge[@id=3]/@odd");
    EXPECT_EQ(validator, "/vac/layer[0]/key-open-edge[@id=3]");
}

// Every diagnostic of every conformance file, in every encoding, has a path in the syntax.
TEST(LocationPath, EveryConformanceDiagnosticFollowsTheSyntax) {
    std::vector<std::string> files = test::filesIn("conformance/invalid", ".vac");
    for (const std::string& v : test::filesIn("conformance/invalid", ".vec")) files.push_back(v);
    for (const std::string& v : test::filesIn("conformance/valid", ".vac")) files.push_back(v);
    std::size_t checked = 0;
    for (const std::string& f : files) {
        std::string bytes = test::readText(f);
        Diagnostics d;
        ReadResult r = readAny(bytes, d);
        if (r.ok()) validate(r.document, ValidateOptions{}, d, &r.sourceMap);
        for (const Diagnostic& x : d.items()) {
            ++checked;
            if (!x.location.path.empty())
                EXPECT_TRUE(std::regex_match(x.location.path, kPath)) << f << ": " << x.location.path;
        }
#if VAC_HAVE_BINARY
        if (!r.ok() || bytes.find("<vac") == std::string::npos) continue;
        std::string bin, error;
        ASSERT_TRUE(writeBinary(r.document, WriteOptions{}, bin).ok());
        Diagnostics db;
        ReadResult rb = readBinary(bin, ReadOptions{}, db);
        if (rb.ok()) validate(rb.document, ValidateOptions{}, db, &rb.sourceMap);
        for (const Diagnostic& x : db.items())
            if (!x.location.path.empty())
                EXPECT_TRUE(std::regex_match(x.location.path, kPath)) << f << " (binary): " << x.location.path;
#endif
    }
    EXPECT_GT(checked, 50u);
}

// An id that holds the path's punctuation cannot break the path.
TEST(LocationPath, IdTextIsQuoted) {
    test::Parsed p = test::parseXml(layerOf("<key-vertex id=\"1/2]\" time=\"0\" position=\"0 0\"/>"));
    ASSERT_FALSE(p.diags.items().empty());
    EXPECT_EQ(p.diags.items().front().location.path, "/vac/layer[0]/key-vertex[@id=1\\x2F2\\x5D]/@id");
}

// 9.6: bytes that are not UTF-8 are shown as \xNN, and reports stay UTF-8 and JSON.
TEST(ReportText, InvalidBytesAreEscaped) {
    EXPECT_EQ(reportText("a\xff"
                         "b"),
              "a\\xFFb");
    EXPECT_EQ(reportText("\xc3\xa9\xc3"), "\xc3\xa9\\xC3");     // é kept, a cut sequence escaped
    EXPECT_EQ(reportText("\xed\xa0\x80"), "\\xED\\xA0\\x80");   // a surrogate
    EXPECT_EQ(reportText("\xc0\xaf"), "\\xC0\\xAF");            // an overlong '/'
    EXPECT_EQ(reportText("tab\there\n"), "tab\\x09here\\x0A");  // controls too (one line each)
    EXPECT_EQ(jsonString("\xff\""), "\"\\\\xFF\\\"\"");
    Diagnostics d;
    ReadResult r = readAny(layerOf("<key-vertex id=\"1\xff\" time=\"0\" position=\"0 0\"/><z\xfe/>"), d);
    ASSERT_FALSE(d.items().empty());
    bool escaped = false;
    for (const Diagnostic& x : d.items()) {
        EXPECT_TRUE(isUtf8(x.message)) << x.message;
        EXPECT_TRUE(isUtf8(x.location.path)) << x.location.path;
        escaped |= x.message.find("\\xFF") != std::string::npos || x.location.path.find("\\xFF") != std::string::npos;
    }
    EXPECT_TRUE(escaped) << test::dump(d);
    FileReport rep;
    rep.file = "f\xff.vac";
    rep.format = "xml";
    rep.readable = r.ok();
    rep.diagnostics = &d;
    std::string json = reportJson({rep});
    EXPECT_TRUE(isUtf8(json));
    EXPECT_NE(json.find("\"file\": \"f\\\\xFF.vac\""), std::string::npos) << json;
    EXPECT_TRUE(isUtf8(formatDiagnostic(rep.file, d.items().front())));
}

// 7.1.1: what is not a .vac at all is NOT_VAC, not XML_SYNTAX.
TEST(FormatDetection, InputThatIsNotAVacIsNotVac) {
    const std::pair<const char*, std::string> cases[] = {
        {"empty", ""},
        {"whitespace", " \n\t"},
        {"png", std::string("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16)},
        {"plain text", "hello, world\n"},
        {"json", "{\"vac\": 1}"},
        {"svg", kHeader + "<svg xmlns=\"http://www.w3.org/2000/svg\"><g></svg>"},  // not even well-formed
        {"other root", "<vac-document version=\"1.0\"/>"},
    };
    for (const auto& [what, bytes] : cases) {
        Diagnostics d;
        Format f = Format::Xml;
        ReadResult r = readAny(bytes, d, &f);
        EXPECT_EQ(r.status, ReadStatus::NotVac) << what;
        EXPECT_EQ(f, Format::Unknown) << what;
        EXPECT_EQ(test::codeNames(d), std::vector<std::string>{"NOT_VAC"}) << what << "\n" << test::dump(d);
    }
    // XML that breaks off, or has no element, is the XML reader's to explain.
    for (const std::string& xml : {kHeader, kHeader + "<vac version=\"1.0\"><layer>"}) {
        Diagnostics d;
        EXPECT_FALSE(readAny(xml, d).ok());
        EXPECT_FALSE(d.has(Code::NotVac)) << xml << test::dump(d);
        EXPECT_TRUE(d.hasFatal());
    }
}

#if VAC_HAVE_BINARY
// A binary file cut inside its signature is a binary file, cut short.
TEST(FormatDetection, TruncatedSignatureIsBinary) {
    for (std::size_t n = 1; n < 8; ++n) {
        Diagnostics d;
        Format f = Format::Unknown;
        ReadResult r = readAny(std::string("\x89VAC\r\n\x1a\n", n), d, &f);
        EXPECT_FALSE(r.ok());
        EXPECT_EQ(f, Format::Binary) << n;
        EXPECT_TRUE(d.has(Code::Truncated)) << n << test::dump(d);
    }
}
#endif
