// SPDX-License-Identifier: MIT
// The well-formedness check of the XML readers (spec 7.1; the .vec importer too, A.2.1).
// pugixml leaves many of XML 1.0's rules unchecked for speed, so a reader first runs this one
// linear pass over the input bytes: it accepts exactly the documents that XML 1.0 (Fifth
// Edition) calls well-formed and that 7.1 allows (UTF-8, no document type declaration), and
// pugixml then parses only those (xml/dom_checks.hpp: parseWellFormed).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "vac/diagnostics.hpp"

namespace vac::xml {

struct WellFormedError {
    Code code = Code::XmlSyntax;  ///< XML_SYNTAX, XML_DTD or XML_ENCODING
    std::size_t offset = 0;       ///< byte offset of the first byte that breaks a rule
    std::string message;
    /// For input that ends too early: where the innermost element still open starts (its
    /// '<'), or SIZE_MAX when none is open.
    std::size_t openOffset = SIZE_MAX;
};

// How messages name the document being read: the file kind and the clause that refuses
// document type declarations and other encodings.
struct WellFormedNames {
    const char* kind = ".vac";
    const char* clause = "spec 7.1";
};
inline constexpr WellFormedNames kVacNames{".vac", "spec 7.1"};
inline constexpr WellFormedNames kVecNames{".vec", "spec A.2.1"};

// Told by checkWellFormed of the markup near the root as the pass meets it, so that a reader
// learns the outline of the document without scanning it again. Offsets are byte offsets in
// the input; `depth` is the number of elements open around the item (0 for the root's own
// tags, 1 for the root's children). Only items inside the root element and at depth 2 or less
// are told, in document order. What was told is meaningful only when checkWellFormed returns
// true.
class OutlineObserver {
public:
    /// A start tag (`empty` for <name .../>); `end` is one past its '>'.
    virtual void startTag(std::size_t depth, const char* name, std::size_t nameLength, std::size_t end, bool empty) = 0;
    /// An end tag from its '<' at `begin` to one past its '>' at `end`.
    virtual void endTag(std::size_t depth, std::size_t begin, std::size_t end) = 0;
    /// A comment, processing instruction or CDATA section ending at `end` (one past its '>').
    virtual void otherMarkup(std::size_t depth, std::size_t end) = 0;

protected:
    ~OutlineObserver() = default;
};

// True when bytes [data, data + size) are a well-formed XML 1.0 document under 7.1; otherwise
// false with the first problem found, in document order. `outline`, when given, is told of
// the markup near the root during the pass.
bool checkWellFormed(const char* data, std::size_t size, WellFormedError& err, const WellFormedNames& names = kVacNames,
                     OutlineObserver* outline = nullptr);

// True when s is an XML 1.0 Name (Fifth Edition: NameStartChar NameChar*, valid UTF-8): what
// a kept attribute's name must be for the XML writer to write it.
bool isXmlName(std::string_view s);

// True when [data, data + size) is exactly one well-formed XML 1.0 element, nothing before or
// after it: what a kept element must be (spec 7.9) for the XML writer to write it verbatim.
bool checkWellFormedElement(const char* data, std::size_t size, WellFormedError& err);

}  // namespace vac::xml
