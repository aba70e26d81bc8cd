// SPDX-License-Identifier: MIT
// SVG paint, colours and lengths for the SVG reader (spec 13.5).
#pragma once

#include <string>
#include <string_view>

#include "vac/types.hpp"

namespace vac::svgin {

/// A fill or stroke: none, a colour, currentColor, or a paint server (url) with an optional
/// fallback colour.
struct Paint {
    enum Kind : std::uint8_t { None, Rgb, Current, Url } kind = None;
    Color color;  ///< Rgb, and Url with a fallback (hasFallback)
    bool hasFallback = false;
};

/// Parses a colour (#rgb, #rrggbb, rgb(), rgba(), a CSS colour name); alpha from rgba().
bool parseColor(std::string_view text, Color& out);
/// Parses a paint; false for text that is neither.
bool parsePaint(std::string_view text, Paint& out);
/// Parses a length in user units (px, or mm, cm, in, pt, pc at 96 per inch); false for
/// other units (em, ex, %) and for text that is not a number.
bool parseLength(std::string_view text, double& out);

std::string_view trim(std::string_view s);

/// The number of SVG and CSS at the start of `text` (no leading space):
///   ["+" | "-"] (digit+ ["." digit*] | "." digit+) [("e" | "E") ["+" | "-"] digit+]
/// converted to the nearest double whatever the C locale (strtod would read "1.5" as 1 in a
/// locale whose decimal mark is a comma). Returns how many characters it used, 0 when `text`
/// does not start with a number or the number is beyond the doubles (then `v` is unchanged).
std::size_t scanNumber(std::string_view text, double& v);

}  // namespace vac::svgin
