#pragma once
// A whole number read from a results file, range-checked: nlohmann's get<>
// of an unsigned type from a JSON float (1e300 in a hand-edited or damaged
// runs.jsonl) is a float-to-integer cast out of range — undefined behaviour,
// found by fuzzing (tests/fuzz/fuzz_results_readers.cpp) — and from a larger
// integer it silently wraps. Here both are an error naming the field.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace plume::scenarios {

template <class Unsigned>
Unsigned whole_number(const nlohmann::json& value, const std::string& field) {
  if (!value.is_number_unsigned() && !(value.is_number_integer() && value.get<std::int64_t>() >= 0)) {
    throw std::runtime_error(field + ": expected a whole number, found " + value.dump());
  }
  const auto v = value.get<std::uint64_t>();
  if (v > std::numeric_limits<Unsigned>::max()) {
    throw std::runtime_error(field + ": expected at most " + std::to_string(std::numeric_limits<Unsigned>::max()) +
                             ", found " + value.dump());
  }
  return static_cast<Unsigned>(v);
}

template <class Unsigned>
Unsigned whole_number_at(const nlohmann::json& object, const char* key) {
  return whole_number<Unsigned>(object.at(key), key);
}

// Each element of a JSON array into a std::array of whole numbers of its size.
template <class Array>
Array whole_numbers_at(const nlohmann::json& object, const char* key) {
  const nlohmann::json& a = object.at(key);
  Array out{};
  if (!a.is_array() || a.size() != out.size()) {
    throw std::runtime_error(std::string(key) + ": expected an array of " + std::to_string(out.size()) +
                             " whole numbers, found " + a.dump().substr(0, 60));
  }
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i] = whole_number<typename Array::value_type>(a[i], std::string(key) + "/" + std::to_string(i));
  }
  return out;
}

}  // namespace plume::scenarios
