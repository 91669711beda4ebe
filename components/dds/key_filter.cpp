#include "components/dds/key_filter.h"

#include <cstring>

namespace plume::components::dds {

namespace {

std::uint32_t read_u32(const std::uint8_t* p, bool little_endian) {
  return little_endian ? (std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 |
                          std::uint32_t{p[3]} << 24)
                       : (std::uint32_t{p[3]} | std::uint32_t{p[2]} << 8 | std::uint32_t{p[1]} << 16 |
                          std::uint32_t{p[0]} << 24);
}

}  // namespace

FirstKey first_key_of(const std::uint8_t* payload, std::size_t length, std::string_view key) {
  // RTPS 2.3, 10.2: a 4-byte encapsulation header (kind, options), then the
  // body, whose alignment starts at 0. The kinds whose first member starts
  // the body: CDR_BE/LE (0, 1) and XCDR2 PLAIN_CDR2_BE/LE (6, 7); a
  // delimited D_CDR2_BE/LE (8, 9) body first carries its 4-byte DHEADER.
  constexpr std::size_t kHeader = 4;
  if (payload == nullptr || length < kHeader + 4 || payload[0] != 0) return FirstKey::kUnreadable;
  std::size_t at = kHeader;
  switch (payload[1]) {
    case 0x00: case 0x01: case 0x06: case 0x07: break;
    case 0x08: case 0x09: at += 4; break;
    default: return FirstKey::kUnreadable;
  }
  const bool little_endian = (payload[1] & 1) != 0;
  if (length < at + 4) return FirstKey::kUnreadable;
  // A CDR string: its length with the terminating NUL, then the characters.
  const std::uint32_t with_nul = read_u32(payload + at, little_endian);
  at += 4;
  if (with_nul == 0 || with_nul > length - at || payload[at + with_nul - 1] != 0) return FirstKey::kUnreadable;
  const std::string_view first(reinterpret_cast<const char*>(payload + at), with_nul - 1);
  if (first.find('\0') != std::string_view::npos) return FirstKey::kUnreadable;
  return first == key ? FirstKey::kEquals : FirstKey::kOther;
}

bool KeyFilter::evaluate(const SerializedPayload& payload, const FilterSampleInfo&, const GUID_t&) const {
  return first_key_of(payload.data, payload.length, key_) != FirstKey::kOther;
}

KeyFilterFactory::ReturnCode_t KeyFilterFactory::create_content_filter(
    const char* filter_class_name, const char*, const eprosima::fastdds::dds::TopicDataType*,
    const char* filter_expression, const ParameterSeq& filter_parameters,
    eprosima::fastdds::dds::IContentFilter*& filter_instance) {
  if (filter_class_name == nullptr || std::strcmp(filter_class_name, kKeyFilterClass) != 0 ||
      filter_expression == nullptr || std::strcmp(filter_expression, kKeyFilterExpression) != 0 ||
      filter_parameters.length() != 1 || filter_parameters[0] == nullptr) {
    return ReturnCode_t::RETCODE_BAD_PARAMETER;
  }
  // Called again with new parameters for a filter it made (an update).
  if (auto* existing = dynamic_cast<KeyFilter*>(filter_instance)) {
    existing->set_key(filter_parameters[0]);
  } else {
    filter_instance = new KeyFilter(filter_parameters[0]);
  }
  return ReturnCode_t::RETCODE_OK;
}

KeyFilterFactory::ReturnCode_t KeyFilterFactory::delete_content_filter(
    const char* filter_class_name, eprosima::fastdds::dds::IContentFilter* filter_instance) {
  if (filter_class_name == nullptr || std::strcmp(filter_class_name, kKeyFilterClass) != 0) {
    return ReturnCode_t::RETCODE_BAD_PARAMETER;
  }
  delete dynamic_cast<KeyFilter*>(filter_instance);
  return ReturnCode_t::RETCODE_OK;
}

KeyFilterFactory& key_filter_factory() {
  static KeyFilterFactory factory;
  return factory;
}

}  // namespace plume::components::dds
