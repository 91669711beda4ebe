#pragma once
// A topic as one typed token (PX4's ORB_ID idea): its logical name, the IDL
// message type it carries and the QoS both ends use, declared once
// (components/topics.h). Bus::advertise(topic) / Bus::subscribe(topic, ...)
// take the type from the token, so a writer and a reader of a declared topic
// cannot disagree on either.

#include "components/qos.h"

namespace plume::components {

template <class T>
struct Topic {
  using Message = T;
  const char* name;  // logical name; a bus may decorate it on the wire (ROS 2's "rt/")
  TopicQos qos = TopicQos::reliable();
};

}  // namespace plume::components
