// The number scanner's exact fast path (src/util/number.cpp) gives the same double, bit for
// bit, as std::from_chars on every input it takes (spec 7.6: the nearest double).
#include <charconv>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "gen/gen_internal.hpp"
#include "util/number.hpp"
#include "vac/types.hpp"

using namespace vac;

namespace {

void expectSameAsFromChars(const std::string& s) {
    const char* p = s.data();
    double fast = 0, ref = 0;
    ASSERT_EQ(detail::scanNumber(p, s.data() + s.size(), fast), detail::NumberStatus::Ok) << s;
    EXPECT_EQ(p, s.data() + s.size()) << s;
    auto r = std::from_chars(s.data(), s.data() + s.size(), ref);
    ASSERT_EQ(r.ec, std::errc()) << s;
    EXPECT_TRUE(sameBits(fast, ref)) << s << ": " << fast << " vs " << ref;
}

}  // namespace

TEST(NumberScan, EdgeCasesMatchFromChars) {
    for (const char* s : {"0", "-0", "0.0", "-0.000", "1", "0.1", "0.3", "1.005", "123.456", "-1807.95", "2.244",
                          "9007199254740992", "9007199254740993", "9007199254740991.5", "18014398509481985",
                          "1234567890123456789", "12345678901234567890", "0.0000000000000000000001",
                          "0.1234567890123456789012", "4503599627370497.5", "1e5", "1.5e-3", "-2E+10",
                          "00000000000000000001.5", "0.30000000000000004", "179769313486231570000000"})
        expectSameAsFromChars(s);
}

TEST(NumberScan, RandomDecimalsMatchFromChars) {
    gen::Rng rng(42);
    for (int i = 0; i < 200000; ++i) {
        std::string s = rng.chance(0.3) ? "-" : "";
        int intDigits = 1 + static_cast<int>(rng.below(17));
        int fracDigits = static_cast<int>(rng.below(24));
        for (int d = 0; d < intDigits; ++d) s += static_cast<char>('0' + rng.below(10));
        if (fracDigits) {
            s += '.';
            for (int d = 0; d < fracDigits; ++d) s += static_cast<char>('0' + rng.below(10));
        }
        expectSameAsFromChars(s);
        if (HasFailure()) break;
    }
}
