#pragma once
/// \file LoadError: a tree that cannot be loaded, naming source, line and element.

#include <stdexcept>
#include <string>

namespace linecrew::bt {

/// Thrown by the XML loader and the factory. what() is "SOURCE:LINE: <ELEMENT>: MESSAGE".
class LoadError : public std::runtime_error {
 public:
  LoadError(std::string source, int line, std::string element, const std::string& message);
  const std::string& source() const noexcept { return source_; }
  int line() const noexcept { return line_; }
  const std::string& element() const noexcept { return element_; }

 private:
  std::string source_;
  int line_;
  std::string element_;
};

}  // namespace linecrew::bt
