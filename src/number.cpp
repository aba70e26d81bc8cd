// SPDX-License-Identifier: MIT
#include "vac/number.hpp"

#include "util/number.hpp"

namespace vac {

bool parseNumber(std::string_view text, double& value) {
    const char* p = text.data();
    const char* end = p + text.size();
    return !text.empty() && detail::scanNumber(p, end, value) == detail::NumberStatus::Ok && p == end;
}

void formatNumber(double value, std::string& out) { detail::appendNumber(out, value); }

bool formatFixed(double value, int decimals, std::string& out) { return detail::appendFixed(out, value, decimals); }

}  // namespace vac
