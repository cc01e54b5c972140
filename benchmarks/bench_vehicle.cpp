// bench_vehicle: RK4 steps per second of the planar truck for each tire model, with the
// Yoshimoto driver and quasi-steady aerodynamics, driving through the paper's gust with
// the parameters of the truck gust case's embedded default.
// The target is the 400 000 steps of a 20 s run (dt = 5e-5 s) in under 0.1 s on one core,
// i.e. 4e6 steps/s; the counter run_20s_s reads the time a whole run would take.
#include <array>
#include <string>

#include <Kokkos_Core.hpp>
#include <benchmark/benchmark.h>

#include "bench_main.hpp"

#include <crosswind/aero.hpp>
#include <crosswind/config.hpp>
#include <crosswind/coupling/truck_gust_case.hpp>
#include <crosswind/vehicle/driver/yoshimoto.hpp>
#include <crosswind/vehicle/planar_vehicle.hpp>
#include <crosswind/vehicle/steering/paper_steering.hpp>
#include <crosswind/vehicle/tire.hpp>

namespace cw = crosswind;
namespace tire = cw::vehicle::tire;

namespace {

template <class Tire>
Tire make();
template <>
tire::Linear make<tire::Linear>() { return tire::Linear{}; }
template <>
tire::MagicFormula make<tire::MagicFormula>() { return tire::MagicFormula(tire::pac2002_truck_315_80R22_5()); }
template <>
tire::Table make<tire::Table>() {
  return tire::Table::from_csv(std::string(CROSSWIND_DATA_DIR) + "/tires/truck_tire_315_80R22.5_table.csv");
}

const cw::coupling::TruckGustCase& paper_case() {
  static const cw::coupling::TruckGustCase k =
      cw::coupling::read_truck_gust_case(cw::io::CaseConfig(cw::coupling::default_truck_gust_toml()));
  return k;
}

template <class Aero>
Aero make_aero();
template <>
cw::aero::QuasiSteady make_aero<cw::aero::QuasiSteady>() {
  return cw::aero::QuasiSteady(paper_case().aero, cw::wind::CrosswindBand(paper_case().gust));
}
template <>
cw::aero::StripTheory make_aero<cw::aero::StripTheory>() {
  return cw::aero::StripTheory(paper_case().aero, cw::wind::CrosswindBand(paper_case().gust), paper_case().strip);
}

template <class Tire, class Aero>
void BM_Rk4Step(benchmark::State& state) {
  using Vehicle = cw::vehicle::PlanarVehicle<Tire, cw::vehicle::driver::Yoshimoto, cw::vehicle::steering::PaperSteering>;
  const Tire t = make<Tire>();
  const Aero aero = make_aero<Aero>();
  const auto& k = paper_case();
  const double dt = k.run.vehicle_dt;
  auto fresh = [&] {
    return Vehicle(k.vehicle, {t, t, t}, cw::vehicle::driver::Yoshimoto(k.driver),
                   cw::vehicle::steering::PaperSteering(k.steering), k.initial);
  };
  Vehicle truck = fresh();
  for (auto _ : state) {
    truck.step(dt, aero);
    if (truck.steps() == 400000) {  // a whole 20 s run done: start again through the gust
      state.PauseTiming();
      truck = fresh();
      state.ResumeTiming();
    }
    benchmark::DoNotOptimize(truck.state());
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["steps/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["run_20s_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) / 400000.0,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK_TEMPLATE(BM_Rk4Step, tire::Linear, cw::aero::QuasiSteady)->Name("rk4_step/linear/quasi_steady");
BENCHMARK_TEMPLATE(BM_Rk4Step, tire::MagicFormula, cw::aero::QuasiSteady)->Name("rk4_step/magic_formula/quasi_steady");
BENCHMARK_TEMPLATE(BM_Rk4Step, tire::Table, cw::aero::QuasiSteady)->Name("rk4_step/table/quasi_steady");
BENCHMARK_TEMPLATE(BM_Rk4Step, tire::MagicFormula, cw::aero::StripTheory)->Name("rk4_step/magic_formula/strip");

} // namespace

CROSSWIND_BENCHMARK_MAIN()
