#pragma once
/// \file The error thrown for malformed input files.

#include <stdexcept>
#include <string>

namespace linecrew::io {

/// Bad input: names the JSON pointer of the offending field and why.
/// what() is "<pointer>: <reason>", e.g. "/uavs/1/battery/capacity: must be > 0".
class InputError : public std::runtime_error {
 public:
  InputError(std::string pointer, std::string reason)
      : std::runtime_error((pointer.empty() ? std::string("/") : pointer) + ": " + reason),
        pointer_(std::move(pointer)),
        reason_(std::move(reason)) {}
  const std::string& pointer() const { return pointer_; }
  const std::string& reason() const { return reason_; }

 private:
  std::string pointer_;
  std::string reason_;
};

}  // namespace linecrew::io
