#pragma once
/// \file checkpoint.hpp
/// \brief Checkpoint files: a binary archive of everything that determines the future of
/// a run, written atomically with a header and a checksum, and the folder that keeps them.
///
/// The archive (io/checkpoint_archive.hpp) holds raw bytes in host byte order (a checkpoint
/// is read back on the machine kind that wrote it, as the restart's bitwise promise needs
/// anyway) and Kokkos Views by their extents and values, so a restored run continues from
/// bit-identical data.
///
/// File layout (little-endian on the usual hosts, host order in any case):
///     "CWCKPT01"                 8 bytes, the magic and format version
///     u64 case hash              io::text_hash of the resolved case (CaseConfig::dump)
///     i64 step, f64 time         where the run stood
///     u64 tag length, tag        what the checkpoint belongs to (a variant's name)
///     u64 payload length, u64 FNV-1a 64 of the payload, payload
/// A file that is short, has another magic, another case hash or another tag, or whose
/// checksum does not match is refused with a message naming the file and the reason.

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <Kokkos_Core.hpp>
#include <fmt/format.h>

#include <crosswind/core/error.hpp>
#include <crosswind/io/atomic_file.hpp>
#include <crosswind/io/checkpoint_archive.hpp>

namespace crosswind::io {

/// A View's rank, extents and values (copied through the host), in its layout's order.
template <class View>
void put_view(CheckpointWriter& out, const View& view) {
  out.put(static_cast<std::uint32_t>(View::rank));
  for (unsigned r = 0; r < View::rank; ++r) out.put(static_cast<std::uint64_t>(view.extent(r)));
  auto host = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), view);
  using value_type = typename View::non_const_value_type;
  static_assert(std::is_trivially_copyable_v<value_type>);
  CROSSWIND_REQUIRE(host.span_is_contiguous(), "checkpoint: View '{}' is not contiguous", view.label());
  out.put_bytes(host.data(), host.span() * sizeof(value_type));
}

/// Into an allocated View of the same extents.
template <class View>
void get_view(CheckpointReader& in, const View& view) {
  const auto rank = in.get<std::uint32_t>();
  CROSSWIND_REQUIRE(rank == View::rank, "{}: View '{}' has rank {} in the checkpoint, {} here", in.origin(),
                    view.label(), rank, View::rank);
  for (unsigned r = 0; r < View::rank; ++r) {
    const auto n = in.get<std::uint64_t>();
    CROSSWIND_REQUIRE(n == view.extent(r), "{}: View '{}' has extent {} along axis {} in the checkpoint, {} here (another grid?)",
                      in.origin(), view.label(), n, r, view.extent(r));
  }
  auto host = Kokkos::create_mirror_view(Kokkos::HostSpace(), view);
  using value_type = typename View::non_const_value_type;
  CROSSWIND_REQUIRE(host.span_is_contiguous(), "checkpoint: View '{}' is not contiguous", view.label());
  const std::size_t n = host.span() * sizeof(value_type);
  std::memcpy(host.data(), in.get_bytes(n), n);
  Kokkos::deep_copy(view, host);
}

/// What a checkpoint's header says.
struct CheckpointHeader {
  std::uint64_t case_hash = 0;
  std::int64_t step = 0;
  double time = 0.0;
  std::string tag;
};

namespace detail {
inline constexpr char checkpoint_magic[8] = {'C', 'W', 'C', 'K', 'P', 'T', '0', '1'};
} // namespace detail

/// Writes a checkpoint file atomically.
inline void write_checkpoint(const std::string& path, const CheckpointHeader& h, const CheckpointWriter& payload) {
  std::string out(detail::checkpoint_magic, 8);
  auto raw = [&out](const auto& v) { out.append(reinterpret_cast<const char*>(&v), sizeof(v)); };
  raw(h.case_hash);
  raw(h.step);
  raw(h.time);
  raw(static_cast<std::uint64_t>(h.tag.size()));
  out += h.tag;
  const std::string& p = payload.bytes();
  raw(static_cast<std::uint64_t>(p.size()));
  raw(fnv1a64(p.data(), p.size()));
  out += p;
  write_text_atomically(path, out);
}

/// Reads and checks a checkpoint file: its header must carry `case_hash` and `tag`.
/// Throws crosswind::Error naming the file and what is wrong with it.
inline CheckpointReader read_checkpoint(const std::string& path, std::uint64_t case_hash, const std::string& tag,
                                        CheckpointHeader* header = nullptr) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  CROSSWIND_REQUIRE(f != nullptr, "checkpoint '{}' cannot be opened: {}", path, std::strerror(errno));
  std::string bytes;
  char buffer[1 << 16];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) bytes.append(buffer, n);
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  CROSSWIND_REQUIRE(!failed, "checkpoint '{}' cannot be read", path);
  std::size_t pos = 0;
  auto take = [&](std::size_t n) {
    if (n > bytes.size() - pos) throw Error(fmt::format("checkpoint '{}' is truncated ({} bytes)", path, bytes.size()));
    const char* p = bytes.data() + pos;
    pos += n;
    return p;
  };
  auto raw = [&](auto& v) { std::memcpy(&v, take(sizeof(v)), sizeof(v)); };
  CROSSWIND_REQUIRE(bytes.size() >= 8 && std::memcmp(bytes.data(), detail::checkpoint_magic, 8) == 0,
                    "'{}' is not a crosswind checkpoint of format 01", path);
  pos = 8;
  CheckpointHeader h;
  raw(h.case_hash);
  raw(h.step);
  raw(h.time);
  std::uint64_t tag_size = 0;
  raw(tag_size);
  h.tag.assign(take(tag_size), tag_size);
  std::uint64_t size = 0, sum = 0;
  raw(size);
  raw(sum);
  CROSSWIND_REQUIRE(h.case_hash == case_hash,
                    "checkpoint '{}' belongs to another case (case hash {:016x}, this run's case has {:016x})", path,
                    h.case_hash, case_hash);
  CROSSWIND_REQUIRE(h.tag == tag, "checkpoint '{}' belongs to '{}', not '{}'", path, h.tag, tag);
  CROSSWIND_REQUIRE(size == bytes.size() - pos, "checkpoint '{}' is truncated: its payload has {} of {} bytes", path,
                    bytes.size() - pos, size);
  CROSSWIND_REQUIRE(fnv1a64(bytes.data() + pos, size) == sum, "checkpoint '{}' is corrupt: its checksum does not match",
                    path);
  if (header) *header = h;
  return CheckpointReader(bytes.substr(pos), path);
}

/// \brief The checkpoints of one tag in a folder: `<folder>/<tag>.<step>.ckpt`, the newest
/// `keep` of them kept.
class CheckpointFolder {
public:
  CheckpointFolder(std::string folder, std::string tag, std::uint64_t case_hash, int keep = 2)
      : folder_(std::move(folder)), tag_(std::move(tag)), hash_(case_hash), keep_(keep) {}

  /// Writes the checkpoint of `step`, then removes all but the newest `keep`.
  void write(std::int64_t step, double time, const CheckpointWriter& payload) const {
    std::filesystem::create_directories(folder_);
    write_checkpoint(path(step), CheckpointHeader{hash_, step, time, tag_}, payload);
    const std::vector<std::int64_t> steps = list();
    for (std::size_t i = static_cast<std::size_t>(keep_); i < steps.size(); ++i) std::remove(path(steps[i]).c_str());
  }

  /// The newest checkpoint that passes every check, newest first; each one refused is
  /// reported through `refused(message)`. Empty optional-like: `found` false.
  struct Found {
    bool found = false;
    CheckpointHeader header;
    CheckpointReader reader{"", ""};
  };
  template <class OnRefused>
  Found newest_valid(OnRefused&& refused) const {
    for (const std::int64_t step : list()) {
      try {
        Found f;
        f.reader = read_checkpoint(path(step), hash_, tag_, &f.header);
        f.found = true;
        return f;
      } catch (const Error& e) {
        refused(std::string(e.what()));
      }
    }
    return {};
  }

  /// Steps of the checkpoint files present, newest first.
  std::vector<std::int64_t> list() const {
    std::vector<std::int64_t> steps;
    std::error_code ec;
    if (!std::filesystem::is_directory(folder_, ec)) return steps;
    const std::string prefix = tag_ + ".", suffix = ".ckpt";
    for (const auto& e : std::filesystem::directory_iterator(folder_, ec)) {
      const std::string name = e.path().filename().string();
      if (name.size() <= prefix.size() + suffix.size() || name.compare(0, prefix.size(), prefix) != 0 ||
          name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
        continue;
      const std::string digits = name.substr(prefix.size(), name.size() - prefix.size() - suffix.size());
      if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos) continue;
      steps.push_back(std::stoll(digits));
    }
    std::sort(steps.rbegin(), steps.rend());
    return steps;
  }
  std::string path(std::int64_t step) const { return fmt::format("{}/{}.{:09d}.ckpt", folder_, tag_, step); }
  const std::string& folder() const { return folder_; }

private:
  std::string folder_, tag_;
  std::uint64_t hash_;
  int keep_;
};

} // namespace crosswind::io
