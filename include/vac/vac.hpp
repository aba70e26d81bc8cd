// SPDX-License-Identifier: MIT
// Umbrella header of the libvac SDK: includes every public header.
//
// The API contract, in short (each header gives the details of its calls):
// - Every fallible call returns a [[nodiscard]] result with ok() (and an explicit bool
//   conversion) and the diagnostics that say why not: ReadResult (diagnostics in the
//   Diagnostics sink passed to the reader), WriteResult (every writer), EvalStatus
//   (evaluation), SliceResult and Frame (what slicing and rendering left out), GenResult,
//   SvgImport, AnimationResult; validate() returns a ValidateSummary. No public function throws
//   for bad input; functions marked noexcept never throw; the others may throw std::bad_alloc.
// - Out of memory (the one statement of it; spec 12.6): a call whose allocation fails throws
//   std::bad_alloc out of the call, and only then; it is never turned into a status, so a
//   ReadStatus, a WriteStatus or a diagnostic always means what the input holds. The program
//   is never terminated (validate() joins its threads first), nothing leaks, and:
//   - what the call only reads (documents, bytes, options) is unchanged;
//   - readers return nothing; validate() returns nothing; the Diagnostics sink may hold part
//     of what they reported and stays usable (clear() it or destroy it);
//   - writers never leave part of a document: a writer that appends to `out` (writeXml,
//     sliceText, sliceJson, renderSvg, renderContactSheet) leaves it as it was, a writer that
//     replaces `out` (writeBinary, writeVec, encodeDocument) leaves it empty;
//   - slice() and the evaluator's queries return nothing; their outputs are destructible and
//     reusable, their content unspecified;
//   - the next call, once memory is there again, gives the normal result (libvac keeps no
//     half-built state). Functions marked noexcept do not allocate.
// - Objects that refer to other objects (Evaluator, DocumentEvaluator, FrameBuilder,
//   LayerBuilder) cannot be built from temporaries; what they refer to must outlive them.
// - Thread-safety: plain values may be used from several threads when each has its own
//   object; const queries of Evaluator, DocumentEvaluator and FrameBuilder may run
//   concurrently; a Diagnostics sink is used by one thread at a time.
// - Names (Code names, format and status names) are stable; the numeric values of Code are not.
#pragma once

#include "vac/animation.hpp"
#include "vac/binary.hpp"
#include "vac/builder.hpp"
#include "vac/diagnostics.hpp"
#include "vac/document.hpp"
#include "vac/eval.hpp"
#include "vac/gen.hpp"
#include "vac/io.hpp"
#include "vac/query.hpp"
#include "vac/read.hpp"
#include "vac/render.hpp"
#include "vac/report.hpp"
#include "vac/slice.hpp"
#include "vac/svg.hpp"
#include "vac/svg_import.hpp"
#include "vac/types.hpp"
#include "vac/validate.hpp"
#include "vac/version.hpp"
#include "vac/vpaint.hpp"
#include "vac/write.hpp"
#include "vac/xml.hpp"
