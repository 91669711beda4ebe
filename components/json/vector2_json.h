#pragma once
// The one JSON form of a 2-vector, for every folder's JSON edge: [x, y].
// nlohmann-json finds this serializer for every Eigen::Vector2d member, so
// from_json/to_json of a struct never spell the conversion out.
#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace nlohmann {

template <>
struct adl_serializer<Eigen::Vector2d> {
  static void to_json(json& j, const Eigen::Vector2d& v) { j = json::array({v.x(), v.y()}); }

  // Requires an array of exactly two numbers; type_error otherwise.
  static void from_json(const json& j, Eigen::Vector2d& v) {
    if (!j.is_array() || j.size() != 2) {
      throw json::type_error::create(302, "expected an array of 2 numbers [x, y], found " + j.dump(), &j);
    }
    v = Eigen::Vector2d(j.at(0).get<double>(), j.at(1).get<double>());
  }
};

}  // namespace nlohmann
