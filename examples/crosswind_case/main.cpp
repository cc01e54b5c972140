// crosswind_case: sets up a flow from a TOML case file and runs it (docs/cases.md). Usage:
//   crosswind_case CASE.toml [--set key=value]... [--out DIR] [--print-case] [--quiet]
// Exit codes: 0 done; 1 bad input (one message naming the key, file or option); 2 the run
// failed (a flow that is no longer finite, naming the step and time; outputs so far kept).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include <Kokkos_Core.hpp>
#include <fmt/format.h>

#include <crosswind/core/log.hpp>
#include <crosswind/coupling/flow_case.hpp>
#include <crosswind/coupling/flow_run_monitor.hpp>

#include "../common/driver_options.hpp"
#include "runners.hpp"

namespace cw = crosswind;

namespace {

const char* usage =
    "usage: crosswind_case CASE.toml [--set key=value]... [--out DIR] [--print-case] [--quiet]\n"
    "  --set key=value  changes one key of the case (TOML value; a bare word is a string)\n"
    "  --out DIR        the outputs' folder (default out/<case file stem>)\n"
    "  --print-case     prints the whole configuration (every key) and exits; without a case\n"
    "                   file, the embedded default, which is also the schema\n"
    "  --quiet          no progress display\n"
    "  the schema and the example cases: docs/cases.md\n";

using Options = cw::examples::DriverOptions;

Options parse(int argc, char** argv) {
  const Options o = cw::examples::parse_driver_options(argc, argv, usage, Options{});
  if (o.case_file.empty() && !o.print_case) throw cw::Error(fmt::format("no case file given\n{}", usage));
  return o;
}

cw::coupling::FlowRunResult run(const cw::coupling::FlowCase& k, const cw::coupling::FlowRunOptions& o) {
  using cw::coupling::ConvectionKind;
  switch (k.convection) {
  case ConvectionKind::upwind1: return crosswind_case::run_upwind1(k, o);
  case ConvectionKind::blended: return crosswind_case::run_blended(k, o);
  case ConvectionKind::kawamura_kuwahara3: return crosswind_case::run_kawamura_kuwahara3(k, o);
  case ConvectionKind::zoned: return crosswind_case::run_zoned(k, o);
  case ConvectionKind::central2: break;
  }
  return crosswind_case::run_central2(k, o);
}

} // namespace

int main(int argc, char** argv) {
  // Kokkos starts only when the case runs, so --print-case writes nothing but TOML (Kokkos
  // prints its start-up warnings on stdout).
  std::optional<Kokkos::ScopeGuard> kokkos;
  try {
    const Options o = parse(argc, argv);
    const std::string schema = cw::coupling::default_flow_case_toml();
    cw::io::CaseConfig config(schema);
    if (!o.case_file.empty()) {
      if (!std::ifstream(o.case_file)) throw cw::Error(fmt::format("cannot read the case file '{}'", o.case_file));
      config.merge_file(o.case_file);
    }
    for (const auto& s : o.sets) config.set(s);
    const cw::coupling::FlowCase k = cw::coupling::read_flow_case(config);
    if (o.print_case) {  // the schema with its comments when nothing was changed
      fmt::print("{}\n", o.case_file.empty() && o.sets.empty() ? schema : config.dump());
      return 0;
    }
    cw::coupling::FlowRunOptions run_options;
    run_options.stem = std::filesystem::path(o.case_file).stem().string();
    run_options.out_dir = o.out.empty() ? "out/" + run_options.stem : o.out;
    run_options.quiet = o.quiet;
    if (o.quiet) cw::log::threshold() = cw::log::Level::warning;
    std::filesystem::create_directories(run_options.out_dir);
    {
      std::ofstream toml(run_options.out_dir + "/case.toml");
      toml << "# Resolved from " << fmt::format("{}", fmt::join(config.sources(), " + ")) << "\n" << config.dump();
      if (!toml) throw cw::Error(fmt::format("cannot write {}/case.toml", run_options.out_dir));
    }
    kokkos.emplace(argc, argv);
    cw::log::info("{}: {} x {} x {} cells, scheme {}, sgs {}, t_end {} s; outputs in {}/", o.case_file,
                  k.axes[0].cells, k.axes[1].cells, k.axes[2].cells, k.convection_name, k.sgs_name, k.t_end,
                  run_options.out_dir);
    const cw::coupling::FlowRunResult r = run(k, run_options);
    fmt::print("{}\n", cw::coupling::flow_run_summary(k, r, run_options.out_dir));
    if (!r.ok) {
      cw::log::error("the run failed at {}; the outputs so far are in {}/", r.failure, run_options.out_dir);
      return 2;
    }
    return 0;
  } catch (const std::exception& e) {
    cw::log::error("{}", e.what());
    return 1;
  }
}
