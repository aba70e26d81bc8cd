// SPDX-License-Identifier: MIT
// The fast paths of src/util/number.cpp give what the general code gives: the scanner the
// same double, bit for bit, as std::from_chars (spec 7.6: the nearest double); the formatter
// the same characters as std::to_chars (shortest round trip, spec 7.10).
#include <charconv>
#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "gen/gen_internal.hpp"
#include "util/number.hpp"
#include "vac/types.hpp"

using namespace vac;

namespace {

// The number s, followed by `after` (which must not continue it): the scanner stops at its end.
void expectSameAsFromChars(const std::string& s, const std::string& after = "") {
    std::string text = s + after;
    const char* p = text.data();
    double fast = 0, ref = 0;
    ASSERT_EQ(detail::scanNumber(p, text.data() + text.size(), fast), detail::NumberStatus::Ok) << text;
    EXPECT_EQ(p, text.data() + s.size()) << text;
    auto r = std::from_chars(s.data(), s.data() + s.size(), ref);
    ASSERT_EQ(r.ec, std::errc()) << s;
    EXPECT_TRUE(sameBits(fast, ref)) << s << ": " << fast << " vs " << ref;
}

// A decimal with 1..maxInt integer digits and 0..maxFraction-1 fraction digits.
std::string randomDecimal(gen::Rng& rng, double negative, int maxInt, int maxFraction) {
    std::string s = rng.chance(negative) ? "-" : "";
    int intDigits = 1 + static_cast<int>(rng.below(maxInt));
    int fracDigits = static_cast<int>(rng.below(maxFraction));
    for (int d = 0; d < intDigits; ++d) s += static_cast<char>('0' + rng.below(10));
    if (fracDigits) {
        s += '.';
        for (int d = 0; d < fracDigits; ++d) s += static_cast<char>('0' + rng.below(10));
    }
    return s;
}

}  // namespace

TEST(NumberScan, EdgeCasesMatchFromChars) {
    for (const char* s : {"0",
                          "-0",
                          "0.0",
                          "-0.000",
                          "1",
                          "0.1",
                          "0.3",
                          "1.005",
                          "123.456",
                          "-1807.95",
                          "2.244",
                          "9007199254740992",
                          "9007199254740993",
                          "9007199254740991.5",
                          "18014398509481985",
                          "1234567890123456789",
                          "12345678901234567890",
                          "0.0000000000000000000001",
                          "0.1234567890123456789012",
                          "4503599627370497.5",
                          "1e5",
                          "1.5e-3",
                          "-2E+10",
                          "00000000000000000001.5",
                          "0.30000000000000004",
                          "179769313486231570000000"})
        expectSameAsFromChars(s);
}

TEST(NumberScan, RandomDecimalsMatchFromChars) {
    gen::Rng rng(42);
    for (int i = 0; i < 200000; ++i) {
        std::string s = randomDecimal(rng, 0.3, 17, 24);
        expectSameAsFromChars(s);
        if (HasFailure()) break;
    }
}

// Numbers inside longer text, as in a curve attribute: digit runs of every length at every
// distance from the end, followed by each kind of byte that ends a number; the scanner stops
// exactly there and never reads past `end`.
TEST(NumberScan, DigitRunsInsideLongerText) {
    gen::Rng rng(7);
    const char* const enders[] = {",", " ", ",2.5 3", "\"", "/", ":", "x", "-", ")", "\x80", "e5"};
    for (int i = 0; i < 100000; ++i) {
        std::string s = randomDecimal(rng, 0.2, 20, 12);
        std::string after = enders[rng.below(sizeof enders / sizeof enders[0])];
        if (after == "e5") {  // an exponent continues the number
            expectSameAsFromChars(s + after, ",1");
        } else {
            for (int pad = static_cast<int>(rng.below(10)); pad > 0; --pad) after += ' ';
            expectSameAsFromChars(s, after);
        }
        if (HasFailure()) break;
    }
}

namespace {

void expectSameAsToChars(double v) {
    char buf[64];
    auto r = std::to_chars(buf, buf + sizeof buf, v);
    std::string ref(buf, r.ptr);
    std::string fast;
    detail::appendNumber(fast, v);
    ASSERT_EQ(fast, ref);
}

}  // namespace

TEST(NumberFormat, ThousandthsMatchToChars) {
    // Every multiple of 0.001 in [-2000, 2000], around powers of ten, and large magnitudes.
    for (std::int64_t n = -2000000; n <= 2000000; ++n) expectSameAsToChars(static_cast<double>(n) / 1000.0);
    for (double p = 1; p < 1e16; p *= 10)
        for (std::int64_t d = -3000; d <= 3000; ++d) {
            expectSameAsToChars((p * 1000.0 + static_cast<double>(d)) / 1000.0);
            expectSameAsToChars(-(p * 1000.0 + static_cast<double>(d)) / 1000.0);
            expectSameAsToChars(p + static_cast<double>(d));
        }
    gen::Rng rng(7);
    for (int i = 0; i < 300000; ++i) {
        double scale = static_cast<double>(std::uint64_t(1) << rng.below(60));
        double n = std::floor(rng.unit() * scale);
        expectSameAsToChars(n / 1000.0);
        expectSameAsToChars(-n / 100.0);
        expectSameAsToChars(rng.range(-1e6, 1e6));  // mostly not thousandths: the general path
    }
    for (double v : {0.0, -0.0, 1e-3, -1e-3, 5e-4, 99999.0, 100000.0, 123456.0, 1e5, 1e12, 999999999999.999, 0.1 + 0.2,
                     1.0 / 3.0, 1e300, 5e-324})
        expectSameAsToChars(v);
}
