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
// - Out of memory: a failed allocation throws std::bad_alloc out of the call (it is not yet
//   turned into an error result). Everything libvac allocates is owned by standard containers,
//   so nothing leaks, and the objects the call was writing to are left valid (destructible and
//   assignable) but with unspecified content.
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
