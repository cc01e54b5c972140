#pragma once
/// \file atomic_file.hpp
/// \brief Writing a whole file so that a reader finds the old one or the complete new
/// one, never a part: the .pvd collections, the VTK snapshots, the checkpoints, the case
/// and summary files. A process killed at any instant leaves at worst a stray `.tmp`;
/// a full disk leaves the old file. (Atomic against the process dying, which the OS
/// survives; there is no fsync, so a power cut may lose the newest file.)

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>

#include <crosswind/core/error.hpp>

namespace crosswind::io {

/// \brief Writes a file atomically: `write(std::ostream&)` fills `path + ".tmp"`, which is
/// flushed, checked and renamed onto `path`.
///
/// On failure (the folder is missing or not writable, the disk is full, `write` throws)
/// the temporary file is removed, `path` is left as it was, and a crosswind::Error naming
/// `path` is thrown (an exception from `write` is rethrown as it is).
template <class Write>
void write_file_atomically(const std::string& path, Write&& write) {
  const std::string tmp = path + ".tmp";
  std::error_code ignored;
  {
    errno = 0;
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    CROSSWIND_REQUIRE(out.is_open(), "cannot write '{}': cannot create the temporary file '{}' (does the folder exist?)",
                      path, tmp);
    try {
      write(static_cast<std::ostream&>(out));
      out.flush();
    } catch (...) {
      out.close();
      std::filesystem::remove(tmp, ignored);
      throw;
    }
    const bool written = out.good();
    out.close();
    const bool closed = !out.fail();
    const int reason = errno;
    if (!(written && closed)) std::filesystem::remove(tmp, ignored);
    CROSSWIND_REQUIRE(written && closed, "cannot write '{}': writing the temporary file '{}' failed: {}", path, tmp,
                      reason != 0 ? std::strerror(reason) : "write error (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) std::filesystem::remove(tmp, ignored);
  CROSSWIND_REQUIRE(!ec, "cannot write '{}': renaming '{}' onto it failed: {}", path, tmp, ec.message());
}

/// `text` as the whole of `path`, atomically (write_file_atomically).
inline void write_text_atomically(const std::string& path, const std::string& text) {
  write_file_atomically(path, [&](std::ostream& out) { out.write(text.data(), static_cast<std::streamsize>(text.size())); });
}

} // namespace crosswind::io
