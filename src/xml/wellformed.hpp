// SPDX-License-Identifier: MIT
// The well-formedness check of the XML reader (spec 7.1). pugixml leaves many of XML 1.0's
// rules unchecked for speed, so the reader first runs this one linear pass over the input
// bytes: it accepts exactly the documents that XML 1.0 (Fifth Edition) calls well-formed and
// that 7.1 allows (UTF-8, no document type declaration), and pugixml then parses only those.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include <pugixml.hpp>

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

// True when bytes [data, data + size) are a well-formed XML 1.0 document under 7.1; otherwise
// false with the first problem found, in document order.
bool checkWellFormed(const char* data, std::size_t size, WellFormedError& err);

// The reader's parse: checkWellFormed, then pugixml in place with the options that give XML's
// attribute-value normalisation, line-end handling and references (so every attribute value
// in `dom` is the one XML defines). False with the problem when the input is not read.
bool parseWellFormed(char* buffer, std::size_t size, pugi::xml_document& dom, WellFormedError& err);

}  // namespace vac::xml
