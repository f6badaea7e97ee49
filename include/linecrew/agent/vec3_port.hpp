#pragma once
/// \file Lets behavior-tree ports carry positions: "x;y;z" literals (BT.CPP's convention,
/// commas accepted too) convert to model::Vec3.

#include <string_view>

#include "linecrew/bt/ports.hpp"
#include "linecrew/model/geometry.hpp"

namespace linecrew::bt {

/// "x;y;z" or "x,y,z" -> Vec3; throws std::invalid_argument on anything else.
template <>
struct Convert<model::Vec3> {
  static model::Vec3 from_string(std::string_view text);
};

}  // namespace linecrew::bt
