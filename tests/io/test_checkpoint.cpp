// Checkpoint files and the output writers under failure:
//  - a checkpoint reads back what was written; one that is corrupt, truncated, of another
//    case or of another tag is refused with a message naming the file and the reason, and
//    the folder then offers the one before; only the newest two are kept;
//  - a CSV writer resumes a file at a checkpoint's length;
//  - a write that fails (here a file size limit, RLIMIT_FSIZE, which fails a write with
//    EFBIG exactly as a full disk fails it with ENOSPC) throws an error naming the file,
//    leaves a CSV of whole rows, and leaves an atomically written file as it was.

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/resource.h>

#include <gtest/gtest.h>

#include <crosswind/io/atomic_file.hpp>
#include <crosswind/io/checkpoint.hpp>
#include <crosswind/io/csv.hpp>

using namespace crosswind;
namespace fs = std::filesystem;

namespace {

std::string fresh_folder(const std::string& name) {
  const std::string dir = (fs::temp_directory_path() / ("crosswind_test_checkpoint_" + name)).string();
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

io::CheckpointWriter payload(double x) {
  io::CheckpointWriter w;
  w.put(x);
  w.put(std::string("state"));
  w.put(std::vector<double>{1.0, 2.0, x});
  return w;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "(no error)";
}

// Lowers the soft file size limit for one scope (SIGXFSZ ignored, so a write past it fails
// with EFBIG instead of killing the process).
class FileSizeLimit {
public:
  explicit FileSizeLimit(rlim_t bytes) {
    getrlimit(RLIMIT_FSIZE, &saved_);
    previous_ = std::signal(SIGXFSZ, SIG_IGN);
    rlimit l = saved_;
    l.rlim_cur = bytes;
    setrlimit(RLIMIT_FSIZE, &l);
  }
  ~FileSizeLimit() {
    setrlimit(RLIMIT_FSIZE, &saved_);
    std::signal(SIGXFSZ, previous_);
  }

private:
  rlimit saved_{};
  void (*previous_)(int) = nullptr;
};

} // namespace

TEST(Checkpoint, ReadsBackWhatWasWritten) {
  const std::string dir = fresh_folder("roundtrip");
  io::CheckpointFolder folder(dir, "coupled", 42);
  folder.write(7, 0.5, payload(3.25));
  auto found = folder.newest_valid([](const std::string& why) { ADD_FAILURE() << why; });
  ASSERT_TRUE(found.found);
  EXPECT_EQ(found.header.step, 7);
  EXPECT_EQ(found.header.time, 0.5);
  EXPECT_EQ(found.reader.get<double>(), 3.25);
  std::string s;
  found.reader.get(s);
  EXPECT_EQ(s, "state");
  std::vector<double> v;
  found.reader.get(v);
  EXPECT_EQ(v, (std::vector<double>{1.0, 2.0, 3.25}));
  EXPECT_TRUE(found.reader.at_end());
  EXPECT_NE(error_of([&] { found.reader.get<double>(); }).find("the checkpoint ends early"), std::string::npos);
}

TEST(Checkpoint, KeepsTheNewestTwo) {
  const std::string dir = fresh_folder("keep");
  io::CheckpointFolder folder(dir, "strip", 1);
  for (int step = 1; step <= 4; ++step) folder.write(step * 100, step * 1.0, payload(step));
  EXPECT_EQ(folder.list(), (std::vector<std::int64_t>{400, 300}));
  EXPECT_FALSE(fs::exists(folder.path(200)));
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().extension(), ".ckpt") << e.path();  // no .tmp left
}

TEST(Checkpoint, RefusesCorruptTruncatedAndForeignFilesAndFallsBack) {
  const std::string dir = fresh_folder("refuse");
  io::CheckpointFolder folder(dir, "coupled", 42);
  folder.write(100, 1.0, payload(1.0));
  folder.write(200, 2.0, payload(2.0));
  const std::string newest = folder.path(200);
  const std::string good = slurp(newest);

  auto refusal = [&](const std::string& contents) {
    {
      std::ofstream(newest, std::ios::binary | std::ios::trunc) << contents;
    }
    std::vector<std::string> why;
    auto found = folder.newest_valid([&](const std::string& w) { why.push_back(w); });
    EXPECT_TRUE(found.found);
    EXPECT_EQ(found.header.step, 100) << "the one before is used";
    EXPECT_EQ(why.size(), 1u);
    return why.empty() ? std::string() : why.front();
  };
  std::string flipped = good;
  flipped[flipped.size() - 3] ^= 0x20;
  EXPECT_NE(refusal(flipped).find("checkpoint '" + newest + "' is corrupt: its checksum does not match"), std::string::npos);
  EXPECT_NE(refusal(good.substr(0, good.size() - 5)).find("is truncated: its payload has"), std::string::npos);
  EXPECT_NE(refusal(good.substr(0, 20)).find("checkpoint '" + newest + "' is truncated (20 bytes)"), std::string::npos);
  EXPECT_NE(refusal("").find("is not a crosswind checkpoint of format 01"), std::string::npos);
  EXPECT_NE(refusal("# a text file\n").find("is not a crosswind checkpoint"), std::string::npos);

  // Another case or another variant's file under this name.
  io::write_checkpoint(newest, {43, 200, 2.0, "coupled"}, payload(2.0));
  EXPECT_NE(refusal(slurp(newest)).find("belongs to another case (case hash 000000000000002b, this run's case has "
                                        "000000000000002a)"),
            std::string::npos);
  io::write_checkpoint(newest, {42, 200, 2.0, "one-way"}, payload(2.0));
  EXPECT_NE(refusal(slurp(newest)).find("belongs to 'one-way', not 'coupled'"), std::string::npos);
}

TEST(CsvResume, CutsTheFileBackToTheCheckpointsLength) {
  const std::string dir = fresh_folder("csv");
  const std::string path = dir + "/a.csv";
  std::uint64_t mark = 0;
  {
    io::CsvWriter w(path, {"t", "x"});
    w.row({0.0, 1.0});
    mark = w.bytes();
    w.row({1.0, 2.0});
    w.row({2.0, 3.0});
    EXPECT_EQ(w.bytes(), fs::file_size(path));
  }
  {
    io::CsvWriter w(path, {"t", "x"}, 10, mark);
    w.row({1.0, 5.0});
  }
  EXPECT_EQ(slurp(path), "t,x\n0,1\n1,5\n");
  EXPECT_NE(error_of([&] { io::CsvWriter(path, {"t", "y"}, 10, mark); }).find("its header is not 't,y'"), std::string::npos);
  EXPECT_NE(error_of([&] { io::CsvWriter(path, {"t", "x"}, 10, 1000); })
                .find("cannot resume CSV file '" + path + "': it has 12 bytes, the checkpoint counts 1000"),
            std::string::npos);
}

TEST(WriteFailure, CsvKeepsWholeRowsAndSaysWhy) {
  const std::string dir = fresh_folder("full");
  const std::string path = dir + "/full.csv";
  std::string message;
  std::uint64_t kept = 0;
  {
    io::CsvWriter w(path, {"t", "value"}, 17);
    FileSizeLimit limit(1000);
    message = error_of([&] {
      for (int n = 0; n < 1000; ++n) {
        w.row({n * 0.1, 1.0 / 3.0 + n});
        kept = w.bytes();
      }
    });
  }
  EXPECT_NE(message.find("cannot write CSV file '" + path + "': File too large (the file keeps its rows up to the last "
                         "whole one)"),
            std::string::npos)
      << message;
  const std::string text = slurp(path);
  EXPECT_EQ(text.size(), kept);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  const io::CsvTable t = io::CsvTable::read(path);  // whole rows only: it parses
  EXPECT_EQ(t.rows(), static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n') - 1));
  EXPECT_GT(t.rows(), 5u);
}

TEST(WriteFailure, AtomicWriteLeavesTheOldFile) {
  const std::string dir = fresh_folder("atomic");
  const std::string path = dir + "/summary.md";
  io::write_text_atomically(path, "old contents\n");
  std::string message;
  {
    FileSizeLimit limit(4096);
    message = error_of([&] { io::write_text_atomically(path, std::string(100000, 'x')); });
  }
  EXPECT_NE(message.find("cannot write '" + path + "': writing the temporary file '" + path + ".tmp' failed"),
            std::string::npos)
      << message;
  EXPECT_EQ(slurp(path), "old contents\n");
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  // A checkpoint too: the previous one stays valid.
  io::CheckpointFolder folder(dir, "v", 9);
  folder.write(1, 0.1, payload(1.0));
  io::CheckpointWriter big;
  big.put(std::string(100000, 'y'));
  {
    FileSizeLimit limit(4096);
    message = error_of([&] { folder.write(2, 0.2, big); });
  }
  EXPECT_NE(message.find("cannot write '" + folder.path(2) + "'"), std::string::npos) << message;
  EXPECT_EQ(folder.list(), (std::vector<std::int64_t>{1}));
}
