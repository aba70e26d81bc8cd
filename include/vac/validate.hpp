// SPDX-License-Identifier: MIT
// The validator: checks a document against every invariant of the catalogue (spec 9,
// spec/invariants.md) and reports into a Diagnostics sink.
#pragma once

#include "vac/diagnostics.hpp"
#include "vac/document.hpp"
#include "vac/read.hpp"

VAC_API_BEGIN
namespace vac {

/// What the validator checks.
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
    double tolerance = 1e-3;  ///< relative distance under which two points agree
    /// Threads that check the document, the calling thread included. 1: the calling thread
    /// alone. N > 1: N threads for every layer. 0 (the default): one per core
    /// (std::thread::hardware_concurrency()) for the layers large enough to gain from it,
    /// the calling thread alone for the others. The report does not depend on it: the same
    /// diagnostics in the same order, byte for byte, whatever the number (spec 9.8).
    unsigned threads = 0;
};

/// The verdict on a document (spec 9.5.1). validate() cannot fail: what it finds is in the sink
/// it reports into, and the summary only counts it, so it may be ignored (it is not
/// [[nodiscard]], unlike the results of the calls that can fail). The counts are those of the whole sink after
/// validation: what the reader reported into it before (a malformed value read as its
/// default, a cell dropped because its id was unreadable, ...) counts as much as what the
/// validator found, so a document whose reading produced an error is never `valid()`.
struct ValidateSummary {
    std::uint64_t errors = 0;                            ///< Fatal and Error occurrences in the sink
    std::uint64_t warnings = 0;                          ///< Warning occurrences in the sink
    std::uint64_t readerErrors = 0;                      ///< of `errors`, those already in the sink before the call
    bool valid() const noexcept { return errors == 0; }  ///< No Fatal or Error in the sink.
};

/// Checks `doc`; `sourceMap` (may be null) gives diagnostics their line:column. A source map
/// means `doc` is what a libvac reader produced: the readers check the document-level values
/// (playback, canvas, meta strings) themselves, with their locations, so the validator does
/// not report them a second time; without one (a document built in memory) it checks them.
/// Pass the sink the reader reported into: the summary covers all of it (a sink that also
/// holds other documents' issues gives their verdict too). Thread-safety: concurrent calls
/// need distinct sinks; `doc` is only read. The threads of `options.threads` are started
/// and joined within the call; the sink is written only from the calling thread.
ValidateSummary validate(const Document& doc, const ValidateOptions& options, Diagnostics& diags,
                         const SourceMap* sourceMap = nullptr);

}  // namespace vac
VAC_API_END
