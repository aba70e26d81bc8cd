// SPDX-License-Identifier: MIT
// Numbers as .vac text writes them (spec 7.6): locale-independent, for tools and exporters that
// read numbers from users or write them beside a document.
#pragma once

#include <string>
#include <string_view>

#include "vac/types.hpp"

VAC_API_BEGIN
namespace vac {

/// Reads `text` as one number of the grammar of spec 7.6
///   ["-"] digit+ ["." digit+] [("e" | "E") ["+" | "-"] digit+]
/// converted to the nearest double, whatever the locale. False, leaving `value` unspecified,
/// when `text` is empty, holds anything else (spaces, a "+" sign, "0x10", "inf", a second
/// number) or overflows to an infinity. Thread-safe.
bool parseNumber(std::string_view text, double& value);

/// Appends the shortest decimal form that reads back as the same double (spec 7.6). Thread-safe.
void formatNumber(double value, std::string& out);

/// Appends `value` rounded to `decimals` places (0..12; clamped), without trailing zeros or a
/// bare point, and "-0" as "0": the compact form of SVG output. False, appending nothing, when
/// `value` is not finite or too long for fixed notation. Thread-safe.
bool formatFixed(double value, int decimals, std::string& out);

}  // namespace vac
VAC_API_END
