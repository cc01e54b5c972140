#pragma once
/// \file csv.hpp
/// \brief Numeric CSV tables with a header line: reading with errors that name the file,
/// line and column, and a small streaming writer.

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <crosswind/core/error.hpp>

namespace crosswind::io {

/// A numeric table read from CSV: named columns of equal length.
class CsvTable {
public:
  const std::string& path() const { return path_; }
  const std::vector<std::string>& names() const { return names_; }
  std::size_t rows() const { return columns_.empty() ? 0 : columns_.front().size(); }
  bool has(const std::string& name) const { return index_of(name) >= 0; }

  /// The column called `name`; throws crosswind::Error naming the file and the column.
  const std::vector<double>& column(const std::string& name) const {
    const int i = index_of(name);
    CROSSWIND_REQUIRE(i >= 0, "{}: no column '{}' (columns: {})", path_, name, fmt::join(names_, ","));
    return columns_[static_cast<std::size_t>(i)];
  }

  /// Reads a CSV file: a header of column names, then rows of finite numbers. Blank lines
  /// and lines starting with '#' are skipped.
  static CsvTable read(const std::string& path) {
    std::ifstream in(path);
    CROSSWIND_REQUIRE(in.good(), "cannot open CSV file '{}'", path);
    CsvTable t;
    t.path_ = path;
    std::string line;
    int line_no = 0;
    while (std::getline(in, line)) {
      ++line_no;
      const auto fields = split(line);
      if (fields.empty() || fields.front().rfind('#', 0) == 0) continue;
      if (t.names_.empty()) {
        t.names_ = fields;
        t.columns_.assign(fields.size(), {});
        continue;
      }
      CROSSWIND_REQUIRE(fields.size() == t.names_.size(), "{}:{}: {} fields, the header has {}", path, line_no,
                        fields.size(), t.names_.size());
      for (std::size_t c = 0; c < fields.size(); ++c) {
        char* end = nullptr;
        const double v = std::strtod(fields[c].c_str(), &end);
        CROSSWIND_REQUIRE(end != fields[c].c_str() && *end == '\0' && std::isfinite(v),
                          "{}:{}: column '{}' holds '{}', not a finite number", path, line_no, t.names_[c], fields[c]);
        t.columns_[c].push_back(v);
      }
    }
    CROSSWIND_REQUIRE(!t.names_.empty(), "CSV file '{}' is empty (no header line)", path);
    CROSSWIND_REQUIRE(t.rows() > 0, "CSV file '{}' has a header but no data rows", path);
    return t;
  }

private:
  int index_of(const std::string& name) const {
    for (std::size_t i = 0; i < names_.size(); ++i)
      if (names_[i] == name) return static_cast<int>(i);
    return -1;
  }
  static std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::string field;
    std::istringstream ss(line);
    while (std::getline(ss, field, ',')) {
      const auto b = field.find_first_not_of(" \t\r");
      const auto e = field.find_last_not_of(" \t\r");
      out.push_back(b == std::string::npos ? std::string{} : field.substr(b, e - b + 1));
    }
    if (out.size() == 1 && out.front().empty()) out.clear();
    return out;
  }

  std::string path_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
};

/// Writes rows of numbers under a header; flushes each row so a run that fails keeps its
/// output so far. Numbers have `digits` significant digits (17: they read back exactly).
///
/// Each row goes out whole (one write, then a flush); a write that fails (a full disk, a
/// file size limit) cuts the file back to its last whole row and throws an Error naming
/// the file and the system's reason, so the file never ends in half a row that reads as
/// data. `bytes()` is the length of the file's whole rows: a checkpoint records it, and a
/// restart reopens the file at that length (the rows written after the checkpoint are
/// written again by the continued run).
class CsvWriter {
public:
  CsvWriter(const std::string& path, const std::vector<std::string>& names, int digits = 10)
      : path_(path), width_(names.size()), digits_(digits) {
    check_digits();
    file_ = std::fopen(path.c_str(), "w");
    CROSSWIND_REQUIRE(file_ != nullptr, "cannot create CSV file '{}': {}", path, std::strerror(errno));
    write(fmt::format("{}\n", fmt::join(names, ",")));
  }
  /// Reopens a file this writer wrote, cut back to its first `resume_at` bytes (a
  /// checkpoint's record of it); the header must be `names`.
  CsvWriter(const std::string& path, const std::vector<std::string>& names, int digits, std::uint64_t resume_at)
      : path_(path), width_(names.size()), digits_(digits) {
    check_digits();
    const std::string header = fmt::format("{}\n", fmt::join(names, ","));
    std::error_code ec;
    const std::uint64_t size = std::filesystem::file_size(path, ec);
    CROSSWIND_REQUIRE(!ec, "cannot resume CSV file '{}': {}", path, ec.message());
    CROSSWIND_REQUIRE(size >= resume_at && resume_at >= header.size(),
                      "cannot resume CSV file '{}': it has {} bytes, the checkpoint counts {}", path, size, resume_at);
    std::string first;
    std::getline(std::ifstream(path), first);
    CROSSWIND_REQUIRE(first + "\n" == header, "cannot resume CSV file '{}': its header is not '{}'", path,
                      header.substr(0, header.size() - 1));
    std::filesystem::resize_file(path, resume_at, ec);
    CROSSWIND_REQUIRE(!ec, "cannot resume CSV file '{}': {}", path, ec.message());
    file_ = std::fopen(path.c_str(), "a");
    CROSSWIND_REQUIRE(file_ != nullptr, "cannot reopen CSV file '{}': {}", path, std::strerror(errno));
    bytes_ = resume_at;
  }
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  ~CsvWriter() {
    if (file_) std::fclose(file_);
  }

  void row(const std::vector<double>& values) {
    CROSSWIND_REQUIRE(values.size() == width_, "{}: row of {} values, header has {}", path_, values.size(), width_);
    std::string line;
    for (std::size_t i = 0; i < values.size(); ++i) fmt::format_to(std::back_inserter(line), "{}{:.{}g}", i == 0 ? "" : ",", values[i], digits_);
    line += '\n';
    write(line);
  }

  const std::string& path() const { return path_; }
  /// Bytes of whole rows (and the header) in the file.
  std::uint64_t bytes() const { return bytes_; }

private:
  void check_digits() const {
    CROSSWIND_REQUIRE(digits_ >= 1 && digits_ <= 17, "CSV file '{}': digits must lie in [1, 17], got {}", path_, digits_);
  }
  void write(const std::string& text) {
    CROSSWIND_REQUIRE(file_ != nullptr, "CSV file '{}': an earlier write failed, nothing more is written", path_);
    errno = 0;
    const bool ok = std::fwrite(text.data(), 1, text.size(), file_) == text.size() && std::fflush(file_) == 0;
    if (ok) {
      bytes_ += text.size();
      return;
    }
    const std::string reason = errno != 0 ? std::strerror(errno) : "write error";
    // Drop what reached the file of this row; the stream is unusable from here on.
    std::fclose(file_);
    file_ = nullptr;
    std::error_code ec;
    std::filesystem::resize_file(path_, bytes_, ec);
    throw Error(fmt::format("cannot write CSV file '{}': {}{}", path_, reason,
                            ec ? fmt::format(" (and cutting it back to its last whole row failed: {})", ec.message())
                               : std::string(" (the file keeps its rows up to the last whole one)")));
  }

  std::string path_;
  std::size_t width_;
  int digits_;
  std::FILE* file_ = nullptr;
  std::uint64_t bytes_ = 0;
};

} // namespace crosswind::io
