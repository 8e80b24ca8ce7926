#pragma once
// InputError: the one exception type for bad input (files, arguments). Its message is a
// single sentence meant for the user; the command line prints it and exits non-zero.
#include <stdexcept>
#include <string>

namespace candide {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace candide
