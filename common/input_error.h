// The one error type for bad input: a file (or channel) and a field, so every tool can
// print the same one-line message and exit with code 2.
#pragma once

#include <stdexcept>
#include <string>

namespace marblebot {

class InputError : public std::runtime_error {
 public:
  InputError(std::string source, std::string field, const std::string& message)
      : std::runtime_error(source + ": " + (field.empty() ? "" : field + ": ") + message),
        source_(std::move(source)),
        field_(std::move(field)) {}

  const std::string& source() const { return source_; }
  const std::string& field() const { return field_; }

 private:
  std::string source_;
  std::string field_;
};

}  // namespace marblebot
