#pragma once
// The in-process bus: synchronous and deterministic. publish() runs every
// matching handler before it returns, in subscription order, on the caller's
// thread. One bus per run and no shared state between buses, so a batch runs
// many buses on many threads. Not thread-safe by itself: one thread per bus.
// participant(name) gives each component a view of the same topics whose
// writers carry an origin of its own (SampleOrigin), numbered in the order
// the views are first asked for; the bus itself has origin 0.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "components/bus.h"

namespace plume::components {

class InProcessBus final : public Bus {
 public:
  InProcessBus();
  ~InProcessBus() override;
  InProcessBus(const InProcessBus&) = delete;
  InProcessBus& operator=(const InProcessBus&) = delete;

  // Delivery is synchronous, so there is never anything pending.
  std::size_t spin_once(std::chrono::microseconds) override { return 0; }
  std::string_view kind() const override { return "inprocess"; }
  Bus& participant(const std::string& name) override;
  const SampleOrigin& origin() const { return origin_; }

  struct Topic;  // implementation detail, public for the port classes in the .cpp

 protected:
  std::shared_ptr<detail::WriterImpl> make_writer(const std::string& topic, const TypeOps& ops,
                                                  const TopicQos& qos, const std::string& key) override;
  std::shared_ptr<detail::ReaderImpl> make_reader(const std::string& topic, const TypeOps& ops,
                                                  const TopicQos& qos, const std::string& key,
                                                  detail::ErasedHandler handler) override;

 private:
  struct Shared;
  InProcessBus(Shared* shared, SampleOrigin origin);
  std::shared_ptr<Topic> topic_for(const std::string& name, const TypeOps& ops);
  std::unique_ptr<Shared> owned_;  // the bus (not a view) owns the topics and its views
  Shared* shared_;                 // ... which its views share
  SampleOrigin origin_;
};

}  // namespace plume::components
