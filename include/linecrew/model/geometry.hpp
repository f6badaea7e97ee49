#pragma once
/// \file Points and distances. Units are metres throughout linecrew.

#include <Eigen/Core>

namespace linecrew::model {

/// A point or displacement in the site frame (x east, y north, z up), metres.
using Vec3 = Eigen::Vector3d;

/// Straight-line distance between two points, metres.
inline double distance(const Vec3& a, const Vec3& b) {
  return (a - b).norm();
}

}  // namespace linecrew::model
