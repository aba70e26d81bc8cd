// SPDX-License-Identifier: MIT
// What the .vac XML reader and the VPaint .vec importer share around pugixml: the parse
// behind the 7.1 pass, and checks on the DOM that pugixml itself does not make.
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "util/xml_wellformed.hpp"
#include "vac/read.hpp"

namespace vac::xml {

// The readers' parse: checkWellFormed, then pugixml in place with the options that give XML's
// attribute-value normalisation, line-end handling and references (so every attribute value
// in `dom` is the one XML defines). False with the problem when the input is not read.
inline bool parseChecked(char* buffer, std::size_t size, pugi::xml_document& dom, WellFormedError& err);

inline bool parseWellFormed(char* buffer, std::size_t size, pugi::xml_document& dom, WellFormedError& err,
                            const WellFormedNames& names = kVacNames) {
    return checkWellFormed(buffer, size, err, names) && parseChecked(buffer, size, dom, err);
}

// The pugixml half of parseWellFormed, for bytes that passed checkWellFormed.
inline bool parseChecked(char* buffer, std::size_t size, pugi::xml_document& dom, WellFormedError& err) {
    pugi::xml_parse_result pr = dom.load_buffer_inplace(buffer, size, pugi::parse_default, pugi::encoding_utf8);
    if (pr) return true;
    // Not expected after the check; kept so that a disagreement can never be read as a document.
    err.code = Code::XmlSyntax;
    err.offset = pr.offset > 0 ? static_cast<std::size_t>(pr.offset) : 0;
    err.message = std::string("not well-formed XML: ") + pr.description();
    return false;
}

// The message of a refused document, with the start of the element still open when the
// input ends too early (7.1).
inline std::string wellFormedMessage(const WellFormedError& err, const LineIndex& lines) {
    std::string msg = err.message;
    if (err.openOffset != SIZE_MAX) {
        std::uint32_t line = 0, column = 0;
        lines.locate(err.openOffset, line, column);
        msg += " (opened at line " + std::to_string(line) + ", column " + std::to_string(column) + ")";
    }
    return msg;
}

// The first element below `root` nested deeper than `limit`, counting `root` at `depth`;
// null when there is none (iterative, so deep input cannot exhaust the stack).
inline pugi::xml_node tooDeep(pugi::xml_node root, std::uint32_t depth, std::uint32_t limit) {
    pugi::xml_node n = root;
    while (n) {
        if (n.first_child()) {
            n = n.first_child();
            if (++depth > limit) return n;
            continue;
        }
        while (n && n != root && !n.next_sibling()) {
            n = n.parent();
            --depth;
        }
        if (!n || n == root) break;
        n = n.next_sibling();
    }
    return {};
}

// The text kept for an unknown element (spec 7.4): its raw serialisation, printed once more
// after a re-parse with the readers' own flags. Text the first print cannot carry (a NUL from
// `&#0;`, whitespace-only runs the parser drops) is thereby normalised, so that reading
// what a writer wrote gives back the same string.
inline std::string keptElementText(pugi::xml_node element) {
    std::ostringstream first;
    element.print(first, "", pugi::format_raw, pugi::encoding_utf8);
    std::string text = first.str();
    pugi::xml_document again;
    if (!again.load_buffer(text.data(), text.size(), pugi::parse_default, pugi::encoding_utf8)) return text;
    std::ostringstream second;
    for (pugi::xml_node n = again.first_child(); n; n = n.next_sibling())
        n.print(second, "", pugi::format_raw, pugi::encoding_utf8);
    return second.str();
}

}  // namespace vac::xml
