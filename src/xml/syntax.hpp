// SPDX-License-Identifier: MIT
// Parsers for the compact attribute syntaxes of the XML encoding (spec 7.7, 7.8): numbers,
// ids, colours, curves, paths, cycles, animated vertices and animated cycles. Each parser
// takes the whole attribute value; on failure it says what is wrong and where (byte offset
// inside the value), with the issue code to report.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "vac/diagnostics.hpp"
#include "vac/read.hpp"
#include "vac/types.hpp"

namespace vac::xml {

struct SyntaxError {
    Code code = Code::BadValue;
    std::size_t offset = 0;  ///< inside the attribute value
    std::string message;
};

bool parseNumber(std::string_view s, double& out, SyntaxError& err);
bool parseId(std::string_view s, Id& out, SyntaxError& err);
bool parseVec2(std::string_view s, Vec2& out, SyntaxError& err);
bool parseColor(std::string_view s, Color& out, SyntaxError& err);
bool parseBool(std::string_view s, bool& out, SyntaxError& err);
bool parseVersion(std::string_view s, std::uint32_t& major, std::uint32_t& minor);

bool parseCurve(std::string_view s, std::vector<Sample>& out, const Limits& limits, SyntaxError& err);
bool parseIdList(std::string_view s, std::vector<Id>& out, const Limits& limits, SyntaxError& err);
bool parsePath(std::string_view s, Path& out, const Limits& limits, SyntaxError& err);
bool parseCycle(std::string_view s, Cycle& out, const Limits& limits, SyntaxError& err);
bool parseCycleList(std::string_view s, std::vector<Cycle>& out, const Limits& limits, SyntaxError& err);
bool parseAnimatedVertex(std::string_view s, AnimatedVertex& out, const Limits& limits, SyntaxError& err);
bool parseAnimatedCycleList(std::string_view s, std::vector<AnimatedCycle>& out, const Limits& limits,
                            SyntaxError& err);

// Writers of the same syntaxes (canonical forms, spec 7.10).
void writeColor(std::string& out, const Color& c);
void writeCurve(std::string& out, const std::vector<Sample>& curve);
void writePath(std::string& out, const Path& p);
void writeCycle(std::string& out, const Cycle& c);
void writeCycleList(std::string& out, const std::vector<Cycle>& cycles);
void writeIdList(std::string& out, const std::vector<Id>& ids);
void writeAnimatedCycleList(std::string& out, const std::vector<AnimatedCycle>& cycles);

}  // namespace vac::xml
