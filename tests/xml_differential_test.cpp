// SPDX-License-Identifier: MIT
// libvac's XML parse stage agrees with libxml2 (an independent XML 1.0 processor) on
// well-formed-or-not and on every element and attribute value, over every XML file of the
// project and the hand-written corpus fuzz/regressions/xml_differential/ (spec 7.1). The fuzz
// target fuzz_xml_differential asserts the same on generated inputs.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>

#include "test_util.hpp"

#if VAC_HAVE_LIBXML2
#include "xml_differential.hpp"

using namespace vac;
using fuzz::XmlVerdict;

namespace {

const char* verdictName(XmlVerdict v) {
    switch (v) {
        case XmlVerdict::BothWellFormed: return "both well-formed";
        case XmlVerdict::BothNotWellFormed: return "both not well-formed";
        case XmlVerdict::Refused: return "refused by 7.1 (DTD, encoding)";
        case XmlVerdict::OutOfReach: return "beyond a libxml2 limit";
        case XmlVerdict::Disagree: return "disagree";
    }
    return "?";
}

std::vector<std::filesystem::path> filesUnder(const std::string& relative) {
    std::vector<std::filesystem::path> files;
    std::error_code ec;
    for (auto it = std::filesystem::recursive_directory_iterator(test::sourcePath(relative), ec);
         !ec && it != std::filesystem::recursive_directory_iterator(); it.increment(ec))
        if (it->is_regular_file()) files.push_back(it->path());
    std::sort(files.begin(), files.end());
    return files;
}

}  // namespace

TEST(XmlDifferential, TheHandWrittenCorpusGetsTheVerdictItsNameSays) {
    std::map<XmlVerdict, int> counts;
    auto files = filesUnder("fuzz/regressions/xml_differential");
    ASSERT_GE(files.size(), 400u);
    for (const auto& path : files) {
        std::string name = path.filename().string();
        std::string bytes = test::readText(path.string());
        fuzz::XmlComparison c = fuzz::compareWithLibxml2(bytes.data(), bytes.size());
        ++counts[c.verdict];
        XmlVerdict expected = name.rfind("nwf-", 0) == 0       ? XmlVerdict::BothNotWellFormed
                              : name.rfind("refused-", 0) == 0 ? XmlVerdict::Refused
                                                               : XmlVerdict::BothWellFormed;
        EXPECT_EQ(verdictName(c.verdict), std::string(verdictName(expected))) << name << ": " << c.detail;
    }
    for (const auto& [v, n] : counts) std::cout << "corpus: " << n << " " << verdictName(v) << "\n";
}

TEST(XmlDifferential, EveryXmlFileOfTheProjectAgrees) {
    std::map<XmlVerdict, int> counts;
    std::size_t files = 0;
    for (const char* dir : {"conformance", "tests/data", "fuzz/regressions", "spec"}) {
        for (const auto& path : filesUnder(dir)) {
            // Every regression input (whatever its target: any bytes must get one verdict), and
            // the XML files elsewhere.
            std::string ext = path.extension().string();
            bool regression = std::string(dir) == "fuzz/regressions";
            if (!regression && ext != ".vac" && ext != ".vec" && ext != ".xml" && ext != ".xsd") continue;
            std::string bytes = test::readText(path.string());
            ++files;
            fuzz::XmlComparison c = fuzz::compareWithLibxml2(bytes.data(), bytes.size());
            ++counts[c.verdict];
            EXPECT_NE(c.verdict, XmlVerdict::Disagree) << path.string() << ": " << c.detail;
        }
    }
    EXPECT_GE(files, 200u);
    EXPECT_GE(counts[XmlVerdict::BothWellFormed], 100);
    for (const auto& [v, n] : counts) std::cout << "project files: " << n << " " << verdictName(v) << "\n";
}

TEST(XmlDifferential, AttributeValuesAfterNormalisationAgree) {
    // Literal tab, line feed, CR LF and CR become spaces; references to them stay.
    std::string text =
        "<vac version=\"1.0\"><layer name=\"a\tb\nc\r\nd\re&#9;&#10;&#13;&#32;f &lt;&amp;&quot;\"/></vac>";
    fuzz::XmlComparison c = fuzz::compareWithLibxml2(text.data(), text.size());
    EXPECT_EQ(c.verdict, XmlVerdict::BothWellFormed) << c.detail;
}

#else

TEST(XmlDifferential, NeedsLibxml2) { GTEST_SKIP() << "libxml2 (libxml2-dev) was not found at configure time"; }

#endif
