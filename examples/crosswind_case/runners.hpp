// The case runner's one function per convection scheme, each in its own translation unit
// (run_scheme.cpp.in, generated per scheme by CMakeLists.txt) so that the solver types
// compile in parallel and a change recompiles only what it touches.
#pragma once

#include <crosswind/coupling/flow_case.hpp>
#include <crosswind/coupling/flow_run_monitor.hpp>

namespace crosswind_case {

using crosswind::coupling::FlowCase;
using crosswind::coupling::FlowRunOptions;
using crosswind::coupling::FlowRunResult;

FlowRunResult run_central2(const FlowCase& k, const FlowRunOptions& o);
FlowRunResult run_upwind1(const FlowCase& k, const FlowRunOptions& o);
FlowRunResult run_blended(const FlowCase& k, const FlowRunOptions& o);
FlowRunResult run_kawamura_kuwahara3(const FlowCase& k, const FlowRunOptions& o);
FlowRunResult run_zoned(const FlowCase& k, const FlowRunOptions& o);

} // namespace crosswind_case
