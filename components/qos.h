#pragma once
// Quality of service a port asks for. The in-process bus honours the same
// semantics; the Fast DDS bus maps each kind to a data_writer / data_reader
// profile in components/dds/profiles/*.xml.

namespace plume::components {

enum class Durability {
  kVolatile,        // only samples published after the reader joined
  kTransientLocal,  // a late reader also gets the writer's last sample(s)
};

// Every topic is reliable; the profiles differ in durability.
struct TopicQos {
  Durability durability = Durability::kVolatile;

  static constexpr TopicQos reliable() { return TopicQos{Durability::kVolatile}; }        // profile plume_reliable
  static constexpr TopicQos latched() { return TopicQos{Durability::kTransientLocal}; }  // profile plume_latched
};

}  // namespace plume::components
