// SPDX-License-Identifier: MIT
// Every text libvac reads or writes is locale-independent (spec 7.6): a program that sets a
// locale whose decimal mark is a comma (as GUI toolkits do from the environment) reads and
// writes the same numbers as one in the "C" locale.
#include <clocale>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_util.hpp"
#include "vac/animation.hpp"
#include "vac/number.hpp"
#include "vac/slice.hpp"
#include "vac/svg_import.hpp"
#include "vac/xml.hpp"

using namespace vac;

namespace {

// Everything the test compares, computed in the current locale.
std::vector<std::string> outputs() {
    std::vector<std::string> out;
    const std::string text = test::readText(test::sourcePath("conformance/valid/animated-vertices.vac"));
    Diagnostics d;
    ReadResult r = readXml(std::string_view(text), ReadOptions{}, d);
    out.push_back(test::dump(d));
    out.push_back(r.ok() ? test::xmlOf(r.document) : "not read");
    SliceResult s = slice(r.document, 0.5);
    out.push_back(test::sliceJsonOf(s.document, 0.5));
    out.push_back(test::svgOf(s.document));

    // SVG import: lengths, colours with fractions, path data with fractions and exponents.
    SvgImport in = readSvgDrawing(
        "<svg xmlns='http://www.w3.org/2000/svg' width='10.5' height='2.5e1'>"
        "<path d='M 0.5,1.25 L 3.75 .5e1 C 1.5 2.5 3.5 4.5 5.25 6.125' stroke='rgb(10.5%, 20%, 30%)'"
        " stroke-width='1.5' stroke-opacity='0.25' fill='none'/></svg>");
    out.push_back(in.error);
    AnimationResult a = buildAnimation({in.drawing});
    Document doc;
    doc.layers.push_back(a.layer);
    out.push_back(a.ok() ? test::xmlOf(doc) : "not built");

    double v = 0;
    out.push_back(parseNumber("1.5", v) ? std::to_string(v * 2 == 3) : "not a number");
    std::string f;
    formatNumber(0.125, f);
    out.push_back(f);
    return out;
}

// A locale whose decimal mark is a comma, or "" when this system has none.
std::string commaLocale() {
    for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "nl_NL.UTF-8", "ru_RU.UTF-8", "de_DE"}) {
        if (!std::setlocale(LC_ALL, name)) continue;
        const bool comma = std::string(std::localeconv()->decimal_point) == ",";
        std::setlocale(LC_ALL, "C");
        if (comma) return name;
    }
    return "";
}

}  // namespace

TEST(Locale, ACommaDecimalMarkChangesNoNumber) {
    const std::string name = commaLocale();
    if (name.empty()) GTEST_SKIP() << "no locale with a comma decimal mark here (scripts/deps.sh makes de_DE.UTF-8)";
    std::setlocale(LC_ALL, "C");
    const std::vector<std::string> inC = outputs();
    ASSERT_NE(inC[1], "not read");
    EXPECT_TRUE(inC[4].empty()) << inC[4];
    EXPECT_EQ(inC[6], "1");
    EXPECT_EQ(inC[7], "0.125");

    ASSERT_TRUE(std::setlocale(LC_ALL, name.c_str()));
    const std::vector<std::string> inComma = outputs();
    std::setlocale(LC_ALL, "C");
    ASSERT_EQ(inC.size(), inComma.size());
    for (std::size_t i = 0; i < inC.size(); ++i) EXPECT_EQ(inC[i], inComma[i]) << "output " << i << " in " << name;
}
