// SPDX-License-Identifier: MIT
// The times at which the tests slice a document (spec/evaluation.md 6.16): every key time,
// just before and just after it (1/64 away, exact in binary), and the middle of every gap
// between consecutive key times.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "util/number.hpp"
#include "vac/document.hpp"
#include "vac/query.hpp"

namespace vac::test {

inline constexpr double kJustAway = 1.0 / 64.0;

inline std::vector<double> documentKeyTimes(const Document& doc) {
    std::vector<double> k;
    for (const Layer& l : doc.layers)
        for (double t : keyTimes(l)) k.push_back(t);
    std::sort(k.begin(), k.end());
    k.erase(std::unique(k.begin(), k.end()), k.end());
    return k;
}

inline std::vector<double> goldenTimes(const Document& doc) {
    std::vector<double> k = documentKeyTimes(doc), t;
    for (std::size_t i = 0; i < k.size(); ++i) {
        t.push_back(k[i] - kJustAway);
        t.push_back(k[i]);
        t.push_back(k[i] + kJustAway);
        if (i + 1 < k.size()) t.push_back((k[i] + k[i + 1]) / 2);
    }
    std::sort(t.begin(), t.end());
    t.erase(std::unique(t.begin(), t.end()), t.end());
    return t;
}

/// Golden times plus `extra` evenly spaced times across the key-time range.
inline std::vector<double> manyTimes(const Document& doc, int extra) {
    std::vector<double> t = goldenTimes(doc), k = documentKeyTimes(doc);
    if (k.size() >= 2)
        for (int i = 0; i <= extra; ++i) t.push_back(k.front() + (k.back() - k.front()) * i / extra);
    std::sort(t.begin(), t.end());
    t.erase(std::unique(t.begin(), t.end()), t.end());
    return t;
}

inline std::string timeName(double t) {
    std::string s = "t";
    detail::appendNumber(s, t);
    return s;
}

}  // namespace vac::test
