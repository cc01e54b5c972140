#pragma once
/// \file error.hpp
/// \brief The error type of crosswind and the always-on precondition check.
///
/// Layers: `static_assert` for policy misuse; `CROSSWIND_REQUIRE` (always on, throws
/// `crosswind::Error` naming the function, the condition and the cause) for bad input;
/// `CROSSWIND_ASSERT` for internal invariants in debug builds only.

#include <cassert>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

namespace crosswind {

/// Every error crosswind raises on purpose: bad input, unreadable files, diverged solvers.
class Error : public std::runtime_error {
public:
  explicit Error(const std::string& what) : std::runtime_error(what) {}
};

namespace detail {
[[noreturn]] inline void throw_requirement(const char* function, const char* condition, const std::string& message) {
  throw Error(fmt::format("{} (in {}, failed: {})", message, function, condition));
}
} // namespace detail

} // namespace crosswind

/// Always-on check of a precondition; the message is an fmt format string with arguments.
#define CROSSWIND_REQUIRE(condition, ...)                                                 \
  do {                                                                                     \
    if (!(condition))                                                                      \
      ::crosswind::detail::throw_requirement(__func__, #condition, ::fmt::format(__VA_ARGS__)); \
  } while (false)

/// Internal invariant, checked in debug builds only.
#define CROSSWIND_ASSERT(condition) assert(condition)
