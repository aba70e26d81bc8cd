// SPDX-License-Identifier: MIT
// The format-independent entry points (vac/io.hpp), byte-span inputs, the public number
// functions (vac/number.hpp) and the atomic file write, as a program using the API sees them.
#include <chrono>
#include <cmath>
#include <iterator>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_util.hpp"
#include "vac/binary.hpp"
#include "vac/io.hpp"
#include "vac/number.hpp"
#include "vac/vpaint.hpp"
#include "vac/xml.hpp"

#if defined(__unix__) || defined(__APPLE__)
#include <sys/stat.h>
#endif

namespace fs = std::filesystem;
using namespace vac;

namespace {

struct Outcome {
    ReadStatus status = ReadStatus::IoError;
    Format format = Format::Unknown;
    std::string xml;          // the document read, as canonical XML ("" when none)
    std::string diagnostics;  // every diagnostic with its location
};

// The bytes read through the span form (the caller keeps them) or the buffer form.
Outcome readThrough(bool span, std::string_view bytes) {
    Outcome o;
    Diagnostics d;
    ReadResult r = span ? readDocument(bytes, ReadOptions{}, d, &o.format)
                        : readDocument(std::vector<char>(bytes.begin(), bytes.end()), ReadOptions{}, d, &o.format);
    o.status = r.status;
    if (r.ok()) o.xml = test::xmlOf(r.document);
    o.diagnostics = test::dump(d);
    return o;
}
Outcome fromSpan(std::string_view bytes) { return readThrough(true, bytes); }
Outcome fromBuffer(std::string_view bytes) { return readThrough(false, bytes); }

void expectSame(const Outcome& a, const Outcome& b, const std::string& what) {
    EXPECT_EQ(a.status, b.status) << what;
    EXPECT_EQ(a.format, b.format) << what;
    EXPECT_EQ(a.xml, b.xml) << what;
    EXPECT_EQ(a.diagnostics, b.diagnostics) << what;
}

// The conformance document as VPaint's .vec (the exporter's output).
std::string vecOf(const std::string& xml) {
    Diagnostics d;
    ReadResult r = readXml(std::string_view(xml), ReadOptions{}, d);
    std::string out;
    EXPECT_TRUE(r.ok() && writeVec(r.document, WriteOptions{}, out).ok());
    return out;
}

std::string temporaryDir(const std::string& name) {
    const auto stamp = std::chrono::steady_clock::now().time_since_epoch().count();
    const fs::path dir = fs::temp_directory_path() / ("vac-io-test-" + name + "-" + std::to_string(stamp));
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir.string();
}

}  // namespace

// A span of bytes the caller keeps reads exactly as the same bytes handed over in a buffer,
// in every encoding and for input that is not a VAC at all.
TEST(IoSpan, ReadsLikeABufferInEveryEncoding) {
    const std::string xml = test::readText(test::sourcePath("conformance/valid/animated-vertices.vac"));
    const std::string binary = test::readText(test::sourcePath("conformance/binary/valid/animated-vertices.vacb"));
    const std::string vec = vecOf(xml);
    const std::vector<std::pair<std::string, std::string>> inputs = {
        {"xml", xml},
        {"binary", binary},
        {"vec", vec},
        {"empty", ""},
        {"png", std::string("\x89PNG\r\n\x1a\n....", 12)},
        {"cut xml", xml.substr(0, xml.size() / 2)},
        {"cut binary", binary.substr(0, binary.size() / 2)},
    };
    for (const auto& [what, bytes] : inputs) expectSame(fromSpan(bytes), fromBuffer(bytes), what);

    Outcome x = fromSpan(xml), b = fromSpan(binary), v = fromSpan(vec);
    EXPECT_EQ(x.status, ReadStatus::Ok);
    EXPECT_EQ(x.format, Format::Xml);
    EXPECT_EQ(b.format, Format::Binary);
    EXPECT_EQ(b.xml, x.xml) << "the binary file of the conformance suite is the same document";
    EXPECT_EQ(v.format, Format::Vec);
    EXPECT_EQ(v.status, ReadStatus::Ok) << v.diagnostics;
    EXPECT_EQ(fromSpan("").status, ReadStatus::NotVac);
}

// The span is only read: the caller's bytes are unchanged (the XML and .vec parsers work in
// place on their own copy).
TEST(IoSpan, LeavesTheCallersBytesAlone) {
    const std::string xml = test::readText(test::sourcePath("conformance/valid/animated-vertices.vac"));
    const std::string before = xml;
    Diagnostics d;
    EXPECT_TRUE(readDocument(std::string_view(xml), ReadOptions{}, d).ok());
    EXPECT_EQ(xml, before);
    const std::string vec = vecOf(xml);
    const std::string vecBefore = vec;
    Diagnostics dv, dw;
    VecFileInfo fromSpanInfo, fromBufferInfo;
    ReadResult a = readVec(std::string_view(vec), ReadOptions{}, dv, &fromSpanInfo);
    ReadResult b = readVec(std::vector<char>(vec.begin(), vec.end()), ReadOptions{}, dw, &fromBufferInfo);
    EXPECT_EQ(vec, vecBefore);
    ASSERT_EQ(a.status, b.status);
    EXPECT_EQ(test::dump(dv), test::dump(dw));
    EXPECT_EQ(fromSpanInfo.version, fromBufferInfo.version);
    EXPECT_EQ(fromSpanInfo.layers, fromBufferInfo.layers);
    if (a.ok()) EXPECT_EQ(test::xmlOf(a.document), test::xmlOf(b.document));
}

TEST(PublicNumbers, ParseTheGrammarOfTheSpecOnly) {
    double v = 0;
    EXPECT_TRUE(parseNumber("1", v));
    EXPECT_EQ(v, 1.0);
    EXPECT_TRUE(parseNumber("-0", v));
    EXPECT_TRUE(std::signbit(v));
    EXPECT_TRUE(parseNumber("1.5E3", v));
    EXPECT_EQ(v, 1500.0);
    EXPECT_TRUE(parseNumber("0.1", v));
    EXPECT_EQ(v, 0.1);
    EXPECT_TRUE(parseNumber("1e-400", v)) << "underflow gives a signed zero";
    EXPECT_EQ(v, 0.0);
    for (const char* bad : {"", " 1", "1 ", "+1", "0x10", "1.", ".5", "inf", "nan", "1e999", "1 2", "1e", "--1"})
        EXPECT_FALSE(parseNumber(bad, v)) << "'" << bad << "'";
}

TEST(PublicNumbers, FormatShortestAndFixed) {
    for (double x : {0.1, -2.5, 1e308, 5e-324, 123456789.125, -0.0}) {
        std::string s = "x=";
        formatNumber(x, s);
        double back = 0;
        ASSERT_TRUE(parseNumber(std::string_view(s).substr(2), back)) << s;
        EXPECT_EQ(std::signbit(back), std::signbit(x)) << s;
        EXPECT_EQ(back, x) << s;
    }
    std::string s;
    formatNumber(0.1, s);
    EXPECT_EQ(s, "0.1");

    std::string f;
    EXPECT_TRUE(formatFixed(2.50, 3, f));
    EXPECT_EQ(f, "2.5");
    f.clear();
    EXPECT_TRUE(formatFixed(-0.0001, 3, f));
    EXPECT_EQ(f, "0") << "-0 is written as 0";
    f.clear();
    EXPECT_TRUE(formatFixed(7.0, 2, f));
    EXPECT_EQ(f, "7") << "no bare point";
    f = "kept";
    EXPECT_FALSE(formatFixed(std::numeric_limits<double>::quiet_NaN(), 2, f));
    EXPECT_FALSE(formatFixed(std::numeric_limits<double>::infinity(), 2, f));
    EXPECT_EQ(f, "kept") << "nothing appended on failure";
}

TEST(AtomicWrite, WritesReplacesAndLeavesNothingBehind) {
    const std::string dir = temporaryDir("atomic");
    const std::string path = dir + "/out.vac";
    ASSERT_TRUE(writeFileAtomic(path, "first").ok());
    EXPECT_EQ(test::readText(path), "first");
    ASSERT_TRUE(writeFileAtomic(path, std::string("second\0with a NUL", 17)).ok());
    EXPECT_EQ(test::readText(path), std::string("second\0with a NUL", 17));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1)
        << "no temporary file is left beside the result";
#if defined(__unix__) || defined(__APPLE__)
    const mode_t mask = ::umask(022);
    ASSERT_TRUE(writeFileAtomic(path, "third").ok());
    ::umask(mask);
    struct stat st;
    ASSERT_EQ(::stat(path.c_str(), &st), 0);
    EXPECT_EQ(st.st_mode & 0777, 0644u) << "the permissions of a newly created file, not mkstemp's 0600";
#endif
    fs::remove_all(dir);
}

TEST(AtomicWrite, FailureIsAnIoErrorAndKeepsTheOldFile) {
    const std::string dir = temporaryDir("atomic-fail");
    WriteResult missing = writeFileAtomic(dir + "/no/such/dir/out.vac", "x");
    EXPECT_EQ(missing.status, WriteStatus::IoError);
    ASSERT_FALSE(missing.diagnostics.empty());
    EXPECT_EQ(missing.diagnostics[0].code, Code::IoError);
    EXPECT_NE(missing.diagnostics[0].message.find("no/such/dir/out.vac"), std::string::npos)
        << missing.diagnostics[0].message;

    // A directory in the way of the rename: the write fails and the directory is untouched.
    const std::string blocked = dir + "/blocked";
    fs::create_directories(blocked + "/inside");
    WriteResult r = writeFileAtomic(blocked, "x");
    EXPECT_EQ(r.status, WriteStatus::IoError);
    EXPECT_TRUE(fs::is_directory(blocked + "/inside"));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1)
        << "the temporary file is removed after a failure";
    fs::remove_all(dir);
}

TEST(AtomicWrite, ReadingADirectoryIsAnIoError) {
    const std::string dir = temporaryDir("read-dir");
    Diagnostics d;
    ReadResult r = readDocumentFile(dir, ReadOptions{}, d);
    EXPECT_EQ(r.status, ReadStatus::IoError);
    EXPECT_TRUE(test::hasCode(d, Code::IoError));
    EXPECT_NE(test::dump(d).find("is a directory"), std::string::npos) << test::dump(d);
    fs::remove_all(dir);
}
