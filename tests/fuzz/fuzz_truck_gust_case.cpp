// libFuzzer target: arbitrary bytes as a truck gust case. The bytes before the first NUL are
// a case file, laid over the embedded default as truck_gust lays the user's file; each line
// after it is a `--set key=value`. Then the case is read and validated, and dumped as
// truck_gust writes case.toml. Bad input must end in a crosswind::Error; anything else
// (a crash, a sanitizer report, another exception, a hang) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include <crosswind/core/error.hpp>
#include <crosswind/coupling/truck_gust_case.hpp>
#include <crosswind/io/case_config.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Parsed once: a copy of the table is several times cheaper than parsing the default again.
  static const crosswind::io::CaseConfig defaults(crosswind::coupling::default_truck_gust_toml());
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = input.find('\0');
  const std::string_view file = input.substr(0, nul);
  try {
    crosswind::io::CaseConfig config = defaults;
    config.merge_text(file, "fuzz.toml");
    if (nul != std::string_view::npos) {
      std::string_view sets = input.substr(nul + 1);
      while (!sets.empty()) {
        const std::size_t eol = sets.find('\n');
        config.set(std::string(sets.substr(0, eol)));
        sets = eol == std::string_view::npos ? std::string_view{} : sets.substr(eol + 1);
      }
    }
    // body.stl names a file to read: the STL reader has its own target, and names made up
    // here would read the machine's files (/dev/zero never ends).
    config.set("body.stl=\"\"");
    const crosswind::coupling::TruckGustCase parsed = crosswind::coupling::read_truck_gust_case(config);
    (void)parsed;
    (void)config.dump();
  } catch (const crosswind::Error&) {
  }
  return 0;
}
