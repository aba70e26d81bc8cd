// The validator: checks a document against every invariant of the catalogue (spec 9,
// spec/invariants.md) and reports into a Diagnostics sink.
#pragma once

#include "vac/diagnostics.hpp"
#include "vac/document.hpp"
#include "vac/read.hpp"

VAC_API_BEGIN
namespace vac {

struct ValidateOptions {
    /// Check the geometric invariants (ends of open key edges on their vertices, closed
    /// curves closed, ...). Two points agree when their distance is at most
    /// tolerance * max(1, |x|, |y|) of the reference point (spec 5.3, spec/invariants.md 11.6):
    /// the default accepts the rounding of files that store positions with 6 digits.
    bool geometry = true;
    /// Also check geometry over time by evaluating every inbetween cell at the key times of
    /// its boundary and between them (spec 6.14). This tier costs far more than the others
    /// (figures in bench/README.md): tools
    /// that only need the combinatorial invariants can turn it off. Needs `geometry`.
    bool evaluated = true;
    double tolerance = 1e-3;
};

struct ValidateSummary {
    std::uint64_t errors = 0;
    std::uint64_t warnings = 0;
    bool valid() const { return errors == 0; }
};

/// Checks `doc`; `sourceMap` (may be null) gives diagnostics their line:column. A source map
/// means `doc` is what a libvac reader produced: the readers check the document-level values
/// (playback, canvas, meta strings) themselves, with their locations, so the validator does
/// not report them a second time; without one (a document built in memory) it checks them.
ValidateSummary validate(const Document& doc, const ValidateOptions& options, Diagnostics& diags,
                         const SourceMap* sourceMap = nullptr);

}  // namespace vac
VAC_API_END
