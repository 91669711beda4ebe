#pragma once
// Included by the generated decoders (idl/cmake/bound_sequences.cmake): a
// sequence longer than its IDL bound makes the sample undecodable, as a
// truncated one does.

#include <fastcdr/exceptions/BadParamException.h>

#include <cstddef>

namespace plume::idl {

inline void check_sequence_length(std::size_t length, std::size_t bound) {
  if (length > bound) {
    throw eprosima::fastcdr::exception::BadParamException("a sequence longer than its IDL bound");
  }
}

}  // namespace plume::idl
