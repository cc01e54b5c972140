#pragma once
// The command line every example driver shares: a case file, --set key=value (repeated),
// --out DIR, --preset NAME (drivers with presets), --print-case, --quiet, --help, and
// Kokkos' own --kokkos-* options (read by Kokkos::ScopeGuard, skipped here). A driver's
// own options go to a callback first; anything else starting with '-' is an error that
// names it and prints the usage.
#include <cstdlib>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <crosswind/core/error.hpp>

namespace crosswind::examples {

struct DriverOptions {
  std::string case_file;
  std::vector<std::string> sets;
  std::string out;
  std::string preset;  ///< empty for drivers without presets
  bool print_case = false;
  bool quiet = false;
};

/// \param defaults    the driver's defaults (out, preset); a non-empty preset enables --preset
/// \param own_option  bool(const std::string& option, const auto& value): takes the driver's
///                    own options, calling value() for an option's argument; false: not its own
template <class OwnOption>
DriverOptions parse_driver_options(int argc, char** argv, const char* usage, DriverOptions defaults,
                                   OwnOption&& own_option) {
  DriverOptions o = std::move(defaults);
  const bool presets = !o.preset.empty();
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw Error(fmt::format("option {} needs a value\n{}", a, usage));
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      fmt::print("{}", usage);
      std::exit(0);
    } else if (own_option(a, value)) {
      continue;
    } else if (a == "--set") {
      o.sets.push_back(value());
    } else if (a == "--preset" && presets) {
      o.preset = value();
    } else if (a == "--out") {
      o.out = value();
    } else if (a == "--print-case") {
      o.print_case = true;
    } else if (a == "--quiet") {
      o.quiet = true;
    } else if (a.rfind("--kokkos-", 0) == 0) {
      continue;
    } else if (!a.empty() && a[0] == '-') {
      throw Error(fmt::format("unknown option '{}'\n{}", a, usage));
    } else {
      if (!o.case_file.empty())
        throw Error(fmt::format("more than one case file given ('{}' and '{}')", o.case_file, a));
      o.case_file = a;
    }
  }
  return o;
}

/// Without driver options of its own.
inline DriverOptions parse_driver_options(int argc, char** argv, const char* usage, DriverOptions defaults) {
  return parse_driver_options(argc, argv, usage, std::move(defaults),
                              [](const std::string&, const auto&) { return false; });
}

} // namespace crosswind::examples
