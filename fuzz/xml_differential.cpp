// SPDX-License-Identifier: MIT
// libvac's parse stage (xml::parseWellFormed, the one vac::readXml runs) against libxml2.
#include "xml_differential.hpp"

#include <algorithm>
#include <cstring>
#include <string_view>
#include <utility>
#include <vector>

#include <libxml/parser.h>
#include <libxml/tree.h>
#include <pugixml.hpp>

#include "util/utf8.hpp"
#include "util/xml_wellformed.hpp"
#include "xml/dom_checks.hpp"

namespace vac::fuzz {

namespace {

using Attributes = std::vector<std::pair<std::string, std::string>>;

const char* str(const xmlChar* s) { return reinterpret_cast<const char*>(s); }

std::string qualifiedName(const xmlChar* name, xmlNsPtr ns) {
    std::string n = str(name);
    if (ns && ns->prefix) n = std::string(str(ns->prefix)) + ":" + n;
    return n;
}

// XML 1.0 NameStartChar other than ':' (the first character of an NCName), for the UTF-8
// character at p of a NUL-terminated name.
bool startsNCName(const char* p) {
    const auto* u = reinterpret_cast<const unsigned char*>(p);
    std::size_t n = detail::utf8SequenceLength(u, u + std::strlen(p));
    return n > 0 && *p != ':' && xml::isXmlName(std::string_view(p, n));
}

// Namespace declarations are attributes to pugixml (and to the reader, which keeps them) but
// not to libxml2: those libxml2 accepted are compared with its namespace definitions.
bool isNamespaceDeclaration(const char* name) {
    if (std::strcmp(name, "xmlns") == 0) return true;
    if (std::strncmp(name, "xmlns:", 6) != 0) return false;
    // libxml2 takes xmlns:P as a declaration of the prefix P (all of it: xmlns:a:b declares
    // "a:b") when P starts as an NCName does, and as an ordinary attribute otherwise
    // (xmlns:, xmlns:4x, or xmlns: followed by the combining U+0300).
    return startsNCName(name + 6);
}

// Without entity substitution libxml2 stores an ampersand of a namespace declaration's value
// (from &amp; or &#38;) as the five characters "&#38;" in the namespace URI, while ordinary
// attribute values come back decoded. No other '&' can be in that string, so the decoding is exact.
std::string namespaceValue(const char* href) {
    std::string v = href;
    for (std::size_t at = v.find("&#38;"); at != std::string::npos; at = v.find("&#38;", at + 1)) v.replace(at, 5, "&");
    return v;
}

std::string compareElement(pugi::xml_node p, xmlNodePtr x) {
    std::string name = qualifiedName(x->name, x->ns);
    if (name != p.name()) return "element <" + std::string(p.name()) + "> is <" + name + "> to libxml2";
    Attributes ours, theirs;
    for (pugi::xml_attribute a : p.attributes()) {
        if (!isNamespaceDeclaration(a.name())) {
            ours.emplace_back(a.name(), a.value());
            continue;
        }
        const char* prefix = a.name()[5] ? a.name() + 6 : nullptr;
        for (xmlNsPtr ns = x->nsDef; ns; ns = ns->next)
            if ((!prefix && !ns->prefix) || (prefix && ns->prefix && std::strcmp(prefix, str(ns->prefix)) == 0)) {
                std::string href = namespaceValue(str(ns->href));
                if (href != a.value())
                    return "on <" + name + ">, " + a.name() + "=\"" + a.value() + "\" is \"" + href + "\" to libxml2";
                break;
            }
    }
    for (xmlAttrPtr a = x->properties; a; a = a->next) {
        xmlChar* v = xmlNodeGetContent(reinterpret_cast<xmlNodePtr>(a));
        theirs.emplace_back(qualifiedName(a->name, a->ns), v ? str(v) : "");
        xmlFree(v);
    }
    std::sort(ours.begin(), ours.end());
    std::sort(theirs.begin(), theirs.end());
    if (ours == theirs) return {};
    for (std::size_t i = 0; i < std::max(ours.size(), theirs.size()); ++i) {
        if (i < ours.size() && i < theirs.size() && ours[i] == theirs[i]) continue;
        std::string o = i < ours.size() ? ours[i].first + "=\"" + ours[i].second + "\"" : "(none)";
        std::string t = i < theirs.size() ? theirs[i].first + "=\"" + theirs[i].second + "\"" : "(none)";
        return "on <" + name + ">, libvac reads " + o + ", libxml2 " + t;
    }
    return {};
}

xmlNodePtr firstElement(xmlNodePtr n) {
    while (n && n->type != XML_ELEMENT_NODE) n = n->next;
    return n;
}

pugi::xml_node firstElement(pugi::xml_node n) {
    while (n && n.type() != pugi::node_element) n = n.next_sibling();
    return n;
}

// Both trees in document order, element by element (iterative).
std::string compareTrees(const pugi::xml_document& dom, xmlDocPtr doc) {
    pugi::xml_node p = firstElement(dom.first_child());
    xmlNodePtr x = firstElement(doc->children);
    std::vector<std::pair<pugi::xml_node, xmlNodePtr>> stack;
    for (;;) {
        if (!p || !x) {
            if (p || x)
                return p ? "libxml2 has no element where libvac has <" + std::string(p.name()) + ">"
                         : "libvac has no element where libxml2 has <" + qualifiedName(x->name, x->ns) + ">";
            if (stack.empty()) return {};
            p = firstElement(stack.back().first.next_sibling());
            x = firstElement(stack.back().second->next);
            stack.pop_back();
            continue;
        }
        std::string d = compareElement(p, x);
        if (!d.empty()) return d;
        stack.emplace_back(p, x);
        p = firstElement(p.first_child());
        x = firstElement(x->children);
    }
}

void silent(void*, const char*, ...) {}

// No network, no DTD loading or attribute defaults, no entity substitution, no size limits:
// the verdict is XML 1.0 well-formedness alone.
constexpr int kLibxml2Options = XML_PARSE_NONET | XML_PARSE_HUGE | XML_PARSE_NOERROR | XML_PARSE_NOWARNING;

bool libxml2WellFormed(const char* data, std::size_t size) {
    xmlParserCtxtPtr ctxt = xmlNewParserCtxt();
    if (!ctxt) return false;
    xmlDocPtr doc =
        xmlCtxtReadMemory(ctxt, size ? data : "", static_cast<int>(size), nullptr, nullptr, kLibxml2Options);
    bool wellFormed = doc && ctxt->wellFormed;
    if (doc) xmlFreeDoc(doc);
    xmlFreeParserCtxt(ctxt);
    return wellFormed;
}

// Deviations of libxml2 2.9 from XML 1.0 found so far, told apart here so that the comparison
// stays exact everywhere else. It accepts version="1." in the XML declaration, which
// VersionNum ('1.' [0-9]+) does not.
bool libxml2AcceptsVersionOneDot(const char* data, std::size_t size, const xml::WellFormedError& err) {
    if (err.code != Code::XmlSyntax || err.offset + 3 > size || err.offset < 1) return false;
    const char* v = data + err.offset;
    char q = v[-1];
    return (q == '"' || q == '\'') && v[0] == '1' && v[1] == '.' && v[2] == q &&
           std::string_view(data, err.offset).find("<?xml") != std::string_view::npos;
}

// Its namespace layer refuses, as a fatal error, a name with a second colon that is not
// followed by a name start character (<a p:q:4="1"/>: "Specification mandates value for
// attribute"), although XML 1.0 makes ':' a name character like any other. Such a refusal is
// told apart by parsing the input again with every ':' replaced by '_', which changes no XML
// 1.0 verdict (both are name start characters and plain characters elsewhere) but keeps the
// namespace layer out.
bool libxml2RefusesOnlyForColons(const char* data, std::size_t size) {
    if (!std::memchr(data, ':', size)) return false;
    std::string copy(data, size);
    std::replace(copy.begin(), copy.end(), ':', '_');
    return libxml2WellFormed(copy.data(), copy.size());
}

// And it takes a NUL byte after the root element for the end of the document, ignoring what
// follows: true when the input up to its first NUL is well-formed.
bool endsAtNul(const char* data, std::size_t size) {
    const void* nul = size ? std::memchr(data, '\0', size) : nullptr;
    if (!nul) return false;
    xml::WellFormedError err;
    return xml::checkWellFormed(data, static_cast<std::size_t>(static_cast<const char*>(nul) - data), err);
}

}  // namespace

XmlComparison compareWithLibxml2(const char* data, std::size_t size) {
    XmlComparison c;
    std::vector<char> copy(data, data + size);
    pugi::xml_document dom;
    xml::WellFormedError err;
    bool ours = xml::parseWellFormed(copy.data(), copy.size(), dom, err);
    if (!ours && (err.code == Code::XmlDtd || err.code == Code::XmlEncoding)) {
        c.verdict = XmlVerdict::Refused;
        c.detail = err.message;
        return c;
    }

    xmlSetGenericErrorFunc(nullptr, silent);
    xmlParserCtxtPtr ctxt = xmlNewParserCtxt();
    if (!ctxt) {
        c.verdict = XmlVerdict::OutOfReach;
        c.detail = "libxml2 has no memory";
        return c;
    }
    xmlDocPtr doc =
        xmlCtxtReadMemory(ctxt, size ? data : "", static_cast<int>(size), nullptr, nullptr, kLibxml2Options);
    const xmlError* e = xmlCtxtGetLastError(ctxt);
    std::string theirs = e && e->message ? e->message : "";
    while (!theirs.empty() && theirs.back() == '\n') theirs.pop_back();
    if (e) theirs += " (line " + std::to_string(e->line) + ")";
    bool theirsWellFormed = doc && ctxt->wellFormed;

    if (!theirsWellFormed &&
        (theirs.find("Excessive depth") != std::string::npos || (e && e->code == XML_ERR_NO_MEMORY))) {
        c.verdict = XmlVerdict::OutOfReach;
        c.detail = theirs;
    } else if (!ours && theirsWellFormed && libxml2AcceptsVersionOneDot(data, size, err)) {
        c.verdict = XmlVerdict::BothNotWellFormed;
        c.detail = "libvac: " + err.message + "; libxml2 accepts version=\"1.\" (a known deviation)";
    } else if (!ours && theirsWellFormed && endsAtNul(data, size)) {
        c.verdict = XmlVerdict::BothNotWellFormed;
        c.detail =
            "libvac: " + err.message + "; libxml2 ends the document at a NUL byte after the root (a known deviation)";
    } else if (ours && !theirsWellFormed && libxml2RefusesOnlyForColons(data, size)) {
        c.verdict = XmlVerdict::BothWellFormed;
        c.detail =
            "libxml2: " + theirs + "; well-formed to it with ':' as '_' (a known deviation of its namespace layer)";
    } else if (ours != theirsWellFormed) {
        c.verdict = XmlVerdict::Disagree;
        c.detail = ours
                       ? "libvac reads it, libxml2 says: " + theirs
                       : "libvac says: " + err.message + " (byte " + std::to_string(err.offset) + "); libxml2 reads it";
    } else if (!ours) {
        c.verdict = XmlVerdict::BothNotWellFormed;
        c.detail = "libvac: " + err.message + "; libxml2: " + theirs;
    } else {
        c.detail = compareTrees(dom, doc);
        c.verdict = c.detail.empty() ? XmlVerdict::BothWellFormed : XmlVerdict::Disagree;
    }
    if (doc) xmlFreeDoc(doc);
    xmlFreeParserCtxt(ctxt);
    return c;
}

}  // namespace vac::fuzz
