// tire_table: writes the tire "database" CSV that crosswind::vehicle::tire::Table reads,
// tabulated from the PAC2002 MagicFormula (the embedded 315/80 R22.5 truck tire, or a TOML
// data set given on the command line). data/tires/truck_tire_315_80R22.5_table.csv is made
// with the defaults:
//
//   tire_table [PAC.toml] [--out FILE.csv] [--fz-max N] [--fz-step N] [--alpha-max RAD] [--alpha-step RAD]

#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <crosswind/core/log.hpp>
#include <crosswind/vehicle/tire.hpp>

namespace {

constexpr const char* usage =
    "usage: tire_table [PAC.toml] [--out FILE.csv] [--fz-max N] [--fz-step N] [--alpha-max RAD] [--alpha-step RAD]\n"
    "  Tabulates the PAC2002 MagicFormula (left tire, crosswind sign convention) over\n"
    "  Fz = 0..fz-max (default 60000 N, step 2500 N) and alpha = -alpha-max..alpha-max\n"
    "  (default 0.5 rad, step 0.005 rad). Without PAC.toml the embedded 315/80 R22.5 truck\n"
    "  tire is used. Output: --out (default tire_table.csv).\n";

double number_argument(const std::string& option, const char* text) {
  char* end = nullptr;
  const double v = std::strtod(text, &end);
  CROSSWIND_REQUIRE(end != text && *end == '\0', "option {} needs a number, got '{}'", option, text);
  return v;
}

} // namespace

int main(int argc, char** argv) {
  namespace tire = crosswind::vehicle::tire;
  try {
    std::string pac_path, out_path = "tire_table.csv";
    double fz_max = 60000.0, fz_step = 2500.0, alpha_max = 0.5, alpha_step = 0.005;
    for (int k = 1; k < argc; ++k) {
      const std::string arg = argv[k];
      const auto value = [&]() -> const char* {
        CROSSWIND_REQUIRE(k + 1 < argc, "option {} needs a value\n{}", arg, usage);
        return argv[++k];
      };
      if (arg == "-h" || arg == "--help") {
        fmt::print("{}", usage);
        return 0;
      } else if (arg == "--out") out_path = value();
      else if (arg == "--fz-max") fz_max = number_argument(arg, value());
      else if (arg == "--fz-step") fz_step = number_argument(arg, value());
      else if (arg == "--alpha-max") alpha_max = number_argument(arg, value());
      else if (arg == "--alpha-step") alpha_step = number_argument(arg, value());
      else if (arg.rfind("--", 0) != 0 && pac_path.empty()) pac_path = arg;
      else throw crosswind::Error(fmt::format("unknown argument '{}'\n{}", arg, usage));
    }

    const tire::Pac2002Params params = pac_path.empty() ? tire::pac2002_truck_315_80R22_5() : tire::load_pac2002(pac_path);
    const tire::MagicFormula model(params);
    const tire::Table table = tire::tabulate(model, tire::uniform_nodes(0.0, fz_max, fz_step),
                                             tire::uniform_nodes(-alpha_max, alpha_max, alpha_step));
    const std::string source = pac_path.empty() ? "the embedded pac2002_truck_315_80R22_5() set" : pac_path;
    table.write_csv(out_path,
                    {"Tire table of crosswind::vehicle::tire::Table, written by the tire_table example.",
                     fmt::format("Tabulated from the PAC2002 MagicFormula (pure side slip, zero camber) of {}.", source),
                     "PAC2002 data: ADAMS/Car truck tire example of Pacejka, 'Tire and Vehicle Dynamics', "
                     "redistributed by Project Chrono as CityBus_Pac02Tire.tir (BSD-3-Clause).",
                     "Left tire, crosswind convention: alpha > 0 when the heading is anticlockwise of the velocity; "
                     "Fy + to the left, Mz + anticlockwise.",
                     "Units: Fz [N], alpha [rad], Fy [N], Mz [N m]."});
    crosswind::log::info("wrote {} ({} loads x {} slip angles) from {}", out_path, table.loads().size(),
                         table.slip_angles().size(), source);
    return 0;
  } catch (const std::exception& e) {
    crosswind::log::error("{}", e.what());
    return 1;
  }
}
