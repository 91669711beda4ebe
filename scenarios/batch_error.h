#pragma once
// A user error about a batch or a results folder (bad shard, a folder
// holding another scenario, a folder another process is writing): the
// commands print it and exit with status 2.

#include <stdexcept>

namespace plume::scenarios {

class BatchError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace plume::scenarios
