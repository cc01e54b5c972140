#pragma once
/// \file pvd_collection.hpp
/// \brief A ParaView time collection (.pvd): the list of snapshot files with their times,
/// rewritten (atomically) each time a snapshot is added, so a run that stops early still
/// leaves a collection that opens.
///
/// Format (ParaView's PVD):
///
///     <VTKFile type="Collection" version="1.0" byte_order="LittleEndian">
///       <Collection>
///         <DataSet timestep="0.5" group="" part="0" file="snapshots/flow_000010.vtr"/>
///         ...
///
/// `file` is relative to the folder of the .pvd, so the output folder can be moved or
/// copied as a whole.

#include <cmath>
#include <filesystem>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include <crosswind/core/error.hpp>
#include <crosswind/io/vtk_rectilinear_writer.hpp>

namespace crosswind::io {

/// \brief The snapshots of a run and their times, kept in a .pvd file.
///
/// Host-only. The collection starts empty and does not read an existing file at its path:
/// constructing one for a path that holds a .pvd starts that file over on the first `add`.
class PvdCollection {
public:
  /// One snapshot of the collection.
  struct Entry {
    double time = 0.0;  ///< simulation time of the snapshot [s]
    std::string file;   ///< path relative to the .pvd's folder, with '/' separators
  };

  /// \param path the .pvd file (its folder must exist when a snapshot is added)
  explicit PvdCollection(std::string path) : path_(std::move(path)) {
    CROSSWIND_REQUIRE(!path_.empty(), "pvd collection: the file path is empty");
  }

  const std::string& path() const { return path_; }
  const std::vector<Entry>& entries() const { return entries_; }

  /// \brief Adds a snapshot and rewrites the .pvd file atomically.
  /// \param time    its time [s]: finite and later than the last snapshot's
  /// \param dataset the snapshot file, absolute or relative to the current directory (it
  ///                is stored relative to the .pvd's folder); it need not exist yet
  /// On failure the collection and the file on disk are as they were before the call.
  void add(double time, const std::string& dataset) {
    CROSSWIND_REQUIRE(std::isfinite(time), "{}: snapshot time {} is not finite", path_, time);
    CROSSWIND_REQUIRE(entries_.empty() || time > entries_.back().time,
                      "{}: snapshot time {} does not come after the last one, {}", path_, time, entries_.back().time);
    CROSSWIND_REQUIRE(!dataset.empty(), "{}: snapshot file path is empty", path_);
    entries_.push_back({time, relative_to_folder(dataset)});
    try {
      write();
    } catch (...) {
      entries_.pop_back();
      throw;
    }
  }

  /// Replaces the entries (a restart's, from its checkpoint) and rewrites the file, which
  /// drops the snapshots a killed run added after that checkpoint; no entries: no file, as
  /// before the first `add`.
  void assign(std::vector<Entry> entries) {
    entries_ = std::move(entries);
    if (!entries_.empty()) {
      write();
    } else {
      std::error_code ec;
      std::filesystem::remove(path_, ec);
    }
  }

  /// Rewrites the .pvd file from the entries (atomically; throws crosswind::Error naming it).
  void write() const {
    io::write_file_atomically(path_, [this](std::ostream& out) {
      out << fmt::format("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"{}\">\n"
                         "  <Collection>\n",
                         detail::host_is_little_endian() ? "LittleEndian" : "BigEndian");
      for (const Entry& e : entries_)
        out << fmt::format("    <DataSet timestep=\"{:.17g}\" group=\"\" part=\"0\" file=\"{}\"/>\n", e.time,
                           detail::xml_escape(e.file));
      out << "  </Collection>\n</VTKFile>\n";
    });
  }

  /// `dataset` relative to the .pvd's folder (lexically: symbolic links are not resolved);
  /// absolute where no relative path exists (another drive on Windows).
  std::string relative_to_folder(const std::string& dataset) const {
    namespace fs = std::filesystem;
    const fs::path folder = fs::absolute(fs::path(path_)).parent_path().lexically_normal();
    const fs::path file = fs::absolute(fs::path(dataset)).lexically_normal();
    const fs::path relative = file.lexically_relative(folder);
    return (relative.empty() ? file : relative).generic_string();
  }

private:
  std::string path_;
  std::vector<Entry> entries_;
};

} // namespace crosswind::io
