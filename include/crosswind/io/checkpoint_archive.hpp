#pragma once
/// \file checkpoint_archive.hpp
/// \brief The in-memory archive of a checkpoint (io/checkpoint.hpp has the files and the
/// Kokkos Views): plain values and strings in one fixed order, read back in that order.
///
/// A type that can be checkpointed has
///     void save_state(io::CheckpointWriter&) const;
///     void restore_state(io::CheckpointReader&);
/// `io::save_state_of` / `io::restore_state_of` call them where a type has them and do
/// nothing for a stateless type (a policy without members that change, such as a tire).

#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <crosswind/core/error.hpp>

namespace crosswind::io {

/// FNV-1a, 64 bit: the checksum of a payload and the hash of a case text.
inline std::uint64_t fnv1a64(const void* data, std::size_t n, std::uint64_t h = 14695981039346656037ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}
inline std::uint64_t text_hash(std::string_view text) { return fnv1a64(text.data(), text.size()); }

/// Builds a checkpoint's payload in memory.
class CheckpointWriter {
public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>, "checkpoint: put() takes plain values; give the type save_state()");
    const auto* p = reinterpret_cast<const char*>(&value);
    bytes_.append(p, sizeof(T));
  }
  void put(const std::string& s) {
    put(static_cast<std::uint64_t>(s.size()));
    bytes_.append(s);
  }
  void put(const std::vector<double>& v) {
    put(static_cast<std::uint64_t>(v.size()));
    bytes_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  }
  void put_bytes(const void* data, std::size_t n) { bytes_.append(static_cast<const char*>(data), n); }
  const std::string& bytes() const { return bytes_; }

private:
  std::string bytes_;
};

/// Reads a payload back in the order it was written; running past its end, or a View of
/// other extents, is an error naming the checkpoint.
class CheckpointReader {
public:
  CheckpointReader(std::string bytes, std::string origin) : bytes_(std::move(bytes)), origin_(std::move(origin)) {}

  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    T value;
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
    return value;
  }
  template <class T>
  void get(T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    std::memcpy(&value, take(sizeof(T)), sizeof(T));
  }
  void get(std::string& s) {
    const auto n = get<std::uint64_t>();
    s.assign(take(n), n);
  }
  void get(std::vector<double>& v) {
    const auto n = get<std::uint64_t>();
    v.resize(n);
    std::memcpy(v.data(), take(n * sizeof(double)), n * sizeof(double));
  }
  /// The next n raw bytes.
  const char* get_bytes(std::size_t n) { return take(n); }
  /// Whether everything was read (a shorter read means the writer and reader disagree).
  bool at_end() const { return pos_ == bytes_.size(); }
  const std::string& origin() const { return origin_; }

private:
  const char* take(std::size_t n) {
    CROSSWIND_REQUIRE(n <= bytes_.size() - pos_, "{}: the checkpoint ends early (reading {} bytes at offset {} of {})",
                      origin_, n, pos_, bytes_.size());
    const char* p = bytes_.data() + pos_;
    pos_ += n;
    return p;
  }
  std::string bytes_;
  std::string origin_;
  std::size_t pos_ = 0;
};

namespace detail {
template <class T, class = void>
struct has_save_state : std::false_type {};
template <class T>
struct has_save_state<T, std::void_t<decltype(std::declval<const T&>().save_state(std::declval<CheckpointWriter&>()))>>
    : std::true_type {};
} // namespace detail

/// t.save_state(out) where T has it; nothing for a stateless type.
template <class T>
void save_state_of(CheckpointWriter& out, const T& t) {
  if constexpr (detail::has_save_state<T>::value) t.save_state(out);
}
template <class T>
void restore_state_of(CheckpointReader& in, T& t) {
  if constexpr (detail::has_save_state<T>::value) t.restore_state(in);
}

} // namespace crosswind::io
