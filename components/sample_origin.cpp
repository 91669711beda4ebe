#include "components/sample_origin.h"

#include <cstdio>

namespace plume::components {

std::string SampleOrigin::text() const {
  std::string out;
  char byte[4];
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    std::snprintf(byte, sizeof byte, i == 0 ? "%02x" : ".%02x", prefix[i]);
    out += byte;
  }
  return out;
}

}  // namespace plume::components
