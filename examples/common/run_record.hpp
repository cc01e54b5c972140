#pragma once
// What a driver's --restart needs besides the case (which is DIR/case.toml, every key
// resolved): DIR/checkpoints/run.ckpt, a checkpoint file of its own (header, case hash,
// checksum; io/checkpoint.hpp), so an edited case.toml is refused before anything runs.
#include <cstdint>
#include <filesystem>
#include <string>

#include <crosswind/core/error.hpp>
#include <crosswind/io/checkpoint.hpp>

namespace crosswind::examples {

struct RunRecord {
  std::string setup;     ///< the driver's own: truck_gust's variants, crosswind_case's case stem
  std::string sources;   ///< the case's layers, as the first run's summary names them
  std::string base_dir;  ///< where the case's relative paths resolve
  double checkpoint_interval = 0.0;
};

inline void write_run_record(const std::string& folder, std::uint64_t case_hash, const RunRecord& r) {
  io::CheckpointWriter w;
  w.put(r.setup);
  w.put(r.sources);
  w.put(r.base_dir);
  w.put(r.checkpoint_interval);
  std::filesystem::create_directories(folder);
  io::write_checkpoint(folder + "/run.ckpt", {case_hash, 0, 0.0, "run"}, w);
}

inline RunRecord read_run_record(const std::string& folder, std::uint64_t case_hash) {
  const std::string path = folder + "/run.ckpt";
  CROSSWIND_REQUIRE(std::filesystem::exists(path),
                    "--restart: {} is missing: the run wrote no checkpoints (start it with --checkpoint-interval)", path);
  io::CheckpointReader in = io::read_checkpoint(path, case_hash, "run");
  RunRecord r;
  in.get(r.setup);
  in.get(r.sources);
  in.get(r.base_dir);
  in.get(r.checkpoint_interval);
  return r;
}

} // namespace crosswind::examples
