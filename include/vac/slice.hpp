// SPDX-License-Identifier: MIT
// The time slice of a VAC (spec/evaluation.md 6.12): at time t, the key cells with time t
// plus the slice of every inbetween cell alive at t, as key cells at t, in the same depth
// order. A slice cell keeps the id of the cell it comes from, so ids stay unique and map
// back to the source; `sources` also gives the source handle of every slice cell.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "vac/eval.hpp"
#include "vac/write.hpp"

VAC_API_BEGIN
namespace vac {

/// A cell the slice had to leave out because it cannot be evaluated (invalid input only;
/// the slice of a valid VAC leaves nothing out): its reference or time does not resolve, its
/// evaluation gives a number that is not finite (EvalError::NonFinite, spec 6.14.1), or a
/// cell its boundary needs was left out.
struct SliceSkip {
    int layer = 0;                      ///< layer index
    Id cell = 0;                        ///< id of the cell left out
    EvalError error = EvalError::None;  ///< why
};

/// The slice and what it left out (its diagnostics). Never holds a number that is not
/// finite: a cell whose slice would is in `skipped` instead (spec 6.12). ok() when nothing was
/// left out; a slice that is not ok() is still usable (the cells that evaluate are there). A
/// plain value that owns everything it holds.
struct [[nodiscard]] SliceResult {
    Document document;  ///< the slice: key cells at t only
    /// sources[l][k]: the source cell of document.layers[l].order[k].
    std::vector<std::vector<CellRef>> sources;
    std::vector<SliceSkip> skipped;                           ///< the cells left out; empty when ok()
    bool ok() const noexcept { return skipped.empty(); }      ///< Nothing was left out.
    explicit operator bool() const noexcept { return ok(); }  ///< ok()
};

/// The slice of one layer at t. Every cell left out is appended to `skipped` (tagged with
/// `layerIndex`); `sources` (may be null) receives the source cell of each slice cell.
/// Thread-safe as the Evaluator's queries are.
Layer sliceLayer(const Evaluator& ev, double t, std::vector<SliceSkip>& skipped,
                 std::vector<CellRef>* sources = nullptr, int layerIndex = 0);

/// Evaluators of every layer of a document, built once, for slicing at many times.
/// Lifetime: keeps a reference to the document, which must outlive it and must not change
/// while it exists (the constructor from a temporary is deleted). Thread-safety: slice() is
/// const and may be called from several threads at once.
class DocumentEvaluator {
public:
    explicit DocumentEvaluator(const Document& doc,
                               EvalOptions options = {});  ///< Builds the evaluator of every layer of `doc`.
    /// Deleted: the evaluator would outlive the temporary document it refers to.
    explicit DocumentEvaluator(const Document&& doc, EvalOptions options = {}) = delete;
    DocumentEvaluator(const DocumentEvaluator&) = delete;
    DocumentEvaluator& operator=(const DocumentEvaluator&) = delete;
    const Document& document() const noexcept { return doc_; }  ///< The document evaluated.
    /// The evaluator of layer i (i < layerCount()).
    const Evaluator& layer(std::size_t i) const { return *layers_[i]; }
    std::size_t layerCount() const noexcept { return layers_.size(); }  ///< Number of layers.
    /// The slice of the whole document at t.
    SliceResult slice(double t) const;

private:
    const Document& doc_;
    std::vector<std::unique_ptr<Evaluator>> layers_;
};

/// The slice of a whole document at t, with the normative sampling options by default (builds
/// the evaluators; use DocumentEvaluator to slice the same document at many times).
/// Thread-safe; `doc` is only read.
SliceResult slice(const Document& doc, double t, EvalOptions options = {});

/// Canonical text form of a slice (6.16), appended to `out`: one line per vertex, edge header,
/// sample and face cycle, numbers in shortest round-trip form. The golden slices use it.
/// Refuses, appending nothing (spec 7.11), a document with a number that is not finite
/// (UNWRITABLE_VALUE), an inbetween cell (UNWRITABLE_CELL) or a depth order that does not list
/// every cell once (UNWRITABLE_DEPTH_ORDER).
WriteResult sliceText(const Document& slice, double t, std::string& out);

/// Compares two canonical texts token by token: words exactly, numbers within
/// absTol + relTol * max(|a|, |b|). On a difference, `why` says where.
bool sameSliceText(const std::string& expected, const std::string& actual, std::string& why, double absTol = 1e-6,
                   double relTol = 1e-9);

/// The slice as JSON, appended to `out`: every cell with its id, type and sampled geometry.
/// Refused as sliceText() (JSON has no number that is not finite).
WriteResult sliceJson(const Document& slice, double t, std::string& out);

}  // namespace vac
VAC_API_END
