// SPDX-License-Identifier: MIT
// Checks on a pugixml DOM that pugixml itself does not make, shared by the .vac XML reader
// and the VPaint .vec importer (both parse with pugixml).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include <pugixml.hpp>

namespace vac::xml {

// pugixml does not check the XML rule that an element's attribute names are unique; a
// repeated one would be kept twice and written twice (not well-formed). Returns the first
// element that repeats one, in document order (iterative: nesting is checked later).
// This pass sees every attribute of the document, so the usual case (a handful of names with
// different first letters) costs no string comparison: pairs are compared only when their
// first letters agree, and elements with many attributes are sorted instead.
inline const char* repeatedName(pugi::xml_node n, std::vector<const char*>& names) {
    names.clear();
    for (pugi::xml_attribute a : n.attributes()) names.push_back(a.name());
    if (names.size() <= 16) {
        for (std::size_t i = 1; i < names.size(); ++i)
            for (std::size_t j = 0; j < i; ++j)
                if (names[i][0] == names[j][0] && std::strcmp(names[i], names[j]) == 0) return names[i];
        return nullptr;
    }
    std::sort(names.begin(), names.end(), [](const char* x, const char* y) { return std::strcmp(x, y) < 0; });
    for (std::size_t i = 1; i < names.size(); ++i)
        if (std::strcmp(names[i - 1], names[i]) == 0) return names[i];
    return nullptr;
}

// From `start` on in document order (its following siblings too), or only within `start`'s
// subtree when `subtreeOnly`. `opaque` (optional): elements of this name have their own
// attributes checked but not their children (a reader that checks those as it reads them).
inline pugi::xml_node repeatedAttribute(pugi::xml_node start, const char*& name, const char* opaque = nullptr,
                                        bool subtreeOnly = false) {
    std::vector<const char*> names;
    for (pugi::xml_node n = start; n;) {
        if (n.type() == pugi::node_element && n.first_attribute() && n.first_attribute().next_attribute())
            if (const char* r = repeatedName(n, names)) {
                name = r;
                return n;
            }
        if (n.first_child() && !(opaque && n.type() == pugi::node_element && std::strcmp(n.name(), opaque) == 0)) {
            n = n.first_child();
            continue;
        }
        while (n && n != start && !n.next_sibling()) n = n.parent();
        if (!n || (subtreeOnly && n == start)) break;
        n = n.next_sibling();
    }
    return {};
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
