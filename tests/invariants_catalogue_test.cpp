// SPDX-License-Identifier: MIT
// spec/invariants.md (chapter 11) and include/vac/codes.def list exactly the same codes, with
// the same default severities and clauses.
#include <map>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "test_util.hpp"
#include "vac/diagnostics.hpp"

using namespace vac;

namespace {
struct Row {
    std::string severity;
    std::string clause;
};
}  // namespace

TEST(InvariantsCatalogue, MatchesCodesDef) {
    std::string text = test::readText(test::sourcePath("spec/invariants.md"));
    ASSERT_FALSE(text.empty());
    // A catalogue row: | `CODE` | severity | clause | statement | minimal violation |
    std::regex row(R"(^\| `([A-Z0-9_]+)` \| (fatal|error|warning|info) \| ([0-9A-Z][0-9.]*) \|)");
    std::map<std::string, Row> spec;
    std::istringstream in(text);
    std::string line;
    while (std::getline(in, line)) {
        std::smatch m;
        if (!std::regex_search(line, m, row)) continue;
        EXPECT_TRUE(spec.emplace(m[1].str(), Row{m[2].str(), m[3].str()}).second)
            << m[1] << " is listed twice in spec/invariants.md";
    }
    for (const CodeInfo& c : allCodes()) {
        auto it = spec.find(c.name);
        if (it == spec.end()) {
            ADD_FAILURE() << c.name << " is in codes.def but not in spec/invariants.md";
            continue;
        }
        EXPECT_EQ(it->second.severity, severityName(c.severity)) << c.name;
        EXPECT_EQ(it->second.clause, c.clause) << c.name;
        spec.erase(it);
    }
    for (const auto& [name, r] : spec) ADD_FAILURE() << name << " is in spec/invariants.md but not in codes.def";
}
