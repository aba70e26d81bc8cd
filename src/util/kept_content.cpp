// SPDX-License-Identifier: MIT
#include "util/kept_content.hpp"

#include "util/cell_attributes.hpp"
#include "util/xml_wellformed.hpp"

namespace vac::detail {

namespace {

bool inList(const char* list, std::string_view name) {
    const char* p = list;
    while (*p) {
        const char* e = p;
        while (*e && *e != ' ') ++e;
        if (std::string_view(p, static_cast<std::size_t>(e - p)) == name) return true;
        p = *e ? e + 1 : e;
    }
    return false;
}

}  // namespace

bool KnownNames::has(std::string_view name) const {
    return cell ? (attributeBit(name) & specOf(type).allowed) != 0 : inList(list, name);
}

std::string keptAttributeProblem(std::string_view name, const KnownNames& known,
                                 const std::vector<ExtraAttribute>& kept, std::size_t before) {
    if (!xml::isXmlName(name)) return "is not an XML name";
    if (known.has(name)) return "is an attribute the element already has";
    for (std::size_t k = 0; k < before && k < kept.size(); ++k)
        if (kept[k].name == name) return "repeats an earlier kept attribute";
    return {};
}

std::string keptElementProblem(std::string_view text) {
    xml::WellFormedError err;
    if (xml::checkWellFormedElement(text.data(), text.size(), err)) return {};
    return "is not one well-formed XML element (byte " + std::to_string(err.offset) + ": " + err.message + ")";
}

}  // namespace vac::detail
