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
    int layer = 0;
    Id cell = 0;
    EvalError error = EvalError::None;
};

/// The slice and what it left out. Never holds a number that is not finite: a cell whose
/// slice would is in `skipped` instead (spec 6.12).
struct [[nodiscard]] SliceResult {
    Document document;
    /// sources[l][k]: the source cell of document.layers[l].order[k].
    std::vector<std::vector<CellRef>> sources;
    std::vector<SliceSkip> skipped;
    bool complete() const { return skipped.empty(); }
};

/// The slice of one layer at t. Every cell left out is appended to `skipped` (tagged with
/// `layerIndex`); `sources` (may be null) receives the source cell of each slice cell.
Layer sliceLayer(const Evaluator& ev, double t, std::vector<SliceSkip>& skipped,
                 std::vector<CellRef>* sources = nullptr, int layerIndex = 0);

/// Evaluators of every layer of a document, built once, for slicing at many times.
class DocumentEvaluator {
public:
    explicit DocumentEvaluator(const Document& doc, EvalOptions options = {});
    const Document& document() const { return doc_; }
    const Evaluator& layer(std::size_t i) const { return *layers_[i]; }
    std::size_t layerCount() const { return layers_.size(); }
    SliceResult slice(double t) const;

private:
    const Document& doc_;
    std::vector<std::unique_ptr<Evaluator>> layers_;
};

/// The slice of a whole document at t (builds the evaluators; use DocumentEvaluator to slice
/// the same document at many times).
SliceResult sliceDocument(const Document& doc, double t, EvalOptions options = {});
/// sliceDocument() with the normative sampling options: the slice and what it left out.
SliceResult slice(const Document& doc, double t);

/// Canonical text form of a slice (6.16), appended to `out`: one line per vertex, edge header,
/// sample and face cycle, numbers in shortest round-trip form. The golden slices use it.
/// Refuses, appending nothing (spec 7.11), a document with a number that is not finite
/// (UNWRITABLE_VALUE), an inbetween cell (UNWRITABLE_CELL) or a depth order that does not list
/// every cell once (UNWRITABLE_DEPTH_ORDER).
WriteResult sliceText(const Document& slice, double t, std::string& out);
/// The same as a string: empty (never a slice text) when refused.
std::string sliceText(const Document& slice, double t);

/// Compares two canonical texts token by token: words exactly, numbers within
/// absTol + relTol * max(|a|, |b|). On a difference, `why` says where.
bool sameSliceText(const std::string& expected, const std::string& actual, std::string& why,
                   double absTol = 1e-6, double relTol = 1e-9);

/// The slice as JSON, appended to `out`: every cell with its id, type and sampled geometry.
/// Refused as sliceText() (JSON has no number that is not finite).
WriteResult sliceJson(const Document& slice, double t, std::string& out);
/// The same as a string: empty when refused.
std::string sliceJson(const Document& slice, double t);

}  // namespace vac
VAC_API_END
