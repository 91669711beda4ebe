#pragma once
// A Fast DDS content filter that passes the samples of one key. Every keyed
// topic of the wire contract leads with its key, a bounded string
// (idl/README.md), so the filter reads that string straight from the CDR
// payload — no deserialization, no type object. Registered on every
// participant of the pool. Fast DDS runs it in the reader, before a sample
// reaches the history and the listener (a vehicle's SensorReading reader
// handles its own readings, not every vehicle's); our writers do not run
// it for their readers (dds_bus.cpp says why).
//
// It only ever drops a sample it can read and prove to be of another key: a
// payload it cannot read (another encoding, truncated) passes, and the
// handler's own checks decide. So correctness never rests on the filter.

#include <fastdds/dds/topic/IContentFilter.hpp>
#include <fastdds/dds/topic/IContentFilterFactory.hpp>

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace plume::components::dds {

// The filter class readers name (ContentFilteredTopic) and the expression
// they give it: its one parameter is the key.
inline constexpr const char* kKeyFilterClass = "PLUME_FIRST_KEY";
inline constexpr const char* kKeyFilterExpression = "first key member = %0";

enum class FirstKey { kEquals, kOther, kUnreadable };

// Compares the first member of an encapsulated CDR payload (XCDR1 plain, or
// XCDR2 plain or delimited, either byte order) read as a string with `key`.
FirstKey first_key_of(const std::uint8_t* payload, std::size_t length, std::string_view key);

class KeyFilter final : public eprosima::fastdds::dds::IContentFilter {
 public:
  explicit KeyFilter(std::string key) : key_(std::move(key)) {}
  bool evaluate(const SerializedPayload& payload, const FilterSampleInfo& info,
                const GUID_t& reader) const override;
  const std::string& key() const { return key_; }
  void set_key(std::string key) { key_ = std::move(key); }

 private:
  std::string key_;
};

class KeyFilterFactory final : public eprosima::fastdds::dds::IContentFilterFactory {
 public:
  ReturnCode_t create_content_filter(const char* filter_class_name, const char* type_name,
                                     const eprosima::fastdds::dds::TopicDataType* data_type,
                                     const char* filter_expression, const ParameterSeq& filter_parameters,
                                     eprosima::fastdds::dds::IContentFilter*& filter_instance) override;
  ReturnCode_t delete_content_filter(const char* filter_class_name,
                                     eprosima::fastdds::dds::IContentFilter* filter_instance) override;
};

// The one factory every participant registers under kKeyFilterClass.
KeyFilterFactory& key_filter_factory();

}  // namespace plume::components::dds
