// SPDX-License-Identifier: MIT
// Helpers for the validator rule tests: a document from cell elements, and the codes found.
#pragma once

#include <string>
#include <vector>

#include "test_util.hpp"

namespace vac::test {

/// A one-layer document holding these cell elements.
inline std::string layerXml(const std::string& cells) {
    return "<vac version=\"1.0\">\n<layer>\n" + cells + "</layer>\n</vac>\n";
}

/// Reads and validates one layer of cells; the codes reported, in order.
inline std::vector<std::string> codesOf(const std::string& cells) {
    return codeNames(parseAndValidate(layerXml(cells)).diags);
}

inline std::vector<std::string> codes(std::initializer_list<const char*> names) {
    return std::vector<std::string>(names.begin(), names.end());
}

/// Replaces the one occurrence of `from` in `text` (fails the test when it is not there once).
std::string replaceOnce(const std::string& text, const std::string& from, const std::string& to);

}  // namespace vac::test
