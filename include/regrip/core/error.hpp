#pragma once
// Errors. Bad user input (files, fields, values) is an InputError naming the file
// and the field, so the CLI can print one clear line and exit with status 2
// (docs/architecture.md, "Conventions"). Misuse of the API by a developer is a
// std::logic_error thrown by REGRIP_CHECK with the failed condition.
#include <stdexcept>
#include <string>

namespace regrip {

/// A problem with user input. `file` and `field` may be empty when unknown.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string field, const std::string& what)
      : std::runtime_error(format(file, field, what)),
        file_(std::move(file)),
        field_(std::move(field)),
        message_(what) {}

  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  /// The message without the file and field prefix.
  const std::string& message() const { return message_; }

 private:
  static std::string format(const std::string& file, const std::string& field, const std::string& what) {
    std::string s;
    if (!file.empty()) s += file;
    if (!field.empty()) s += (s.empty() ? "" : ": ") + std::string("field '") + field + "'";
    return s.empty() ? what : s + ": " + what;
  }
  std::string file_, field_, message_;
};

namespace detail {
[[noreturn]] void checkFailed(const char* cond, const char* file, int line, const std::string& msg);
}  // namespace detail

}  // namespace regrip

/// Throws std::logic_error naming the condition when a precondition fails.
#define REGRIP_CHECK(cond, msg)                                                 \
  do {                                                                          \
    if (!(cond)) ::regrip::detail::checkFailed(#cond, __FILE__, __LINE__, msg); \
  } while (false)
