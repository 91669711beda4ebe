#pragma once
// The DDS partition that carries one key's samples (idl/README.md,
// "Partitions"). A writer advertised for a key (Bus::advertise_to_key)
// publishes in it and in the default partition ""; a reader of that key
// (Bus::subscribe_to_key) reads it alone. Fast DDS matches a writer and a
// reader only if they share a partition, so such a reader matches its own
// key's writers and never another key's — their samples are never sent to it
// — while a reader without a partition (the scorer, a foreign vehicle) still
// matches every writer through "". Under DDS Security a writer's first
// partition is its identity instead of "", and readers of every key read "*".

#include <stdexcept>
#include <string>

namespace plume::components::dds {

inline constexpr const char* kKeyPartitionPrefix = "plume/key/";

// Throws std::invalid_argument for an empty key or one holding a partition
// wildcard (fnmatch's * ? [ ] or its escape \), which would match other keys'
// partitions too.
inline std::string key_partition(const std::string& key) {
  if (key.empty() || key.find_first_of("*?[]\\") != std::string::npos) {
    throw std::invalid_argument("'" + key + "' cannot name a DDS partition: it is empty or holds one of * ? [ ] \\");
  }
  return kKeyPartitionPrefix + key;
}

}  // namespace plume::components::dds
