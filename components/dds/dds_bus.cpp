#include "components/dds/dds_bus.h"

#include <fastdds/dds/core/condition/StatusCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/publisher/qos/PublisherQos.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/SubscriberQos.hpp>
#include <fastdds/dds/topic/ContentFilteredTopic.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>
#include <vector>

#include "components/dds/key_partition.h"
#include "components/dds/participant_pool.h"
#include "components/dds/qos_mismatch.h"
#include "components/dds/ros2_wire_type.h"
#include "components/dds/secure_peers.h"

namespace plume::components {

namespace fdds = eprosima::fastdds::dds;

namespace {

// Keyless (ROS 2 mode) topics have one instance: their profiles hold as
// many samples in it as keyed ones hold in all instances (plume_profiles.xml).
const char* profile_for(const TopicQos& qos, bool keyless) {
  if (qos.durability == Durability::kTransientLocal) return keyless ? "plume_latched_keyless" : "plume_latched";
  return keyless ? "plume_reliable_keyless" : "plume_reliable";
}

// Topics and types belong to the participant, shared by every DdsBus on it.
fdds::Topic& topic_on(fdds::DomainParticipant& participant, const std::string& wire_name,
                      const TypeOps& ops, bool ros2) {
  static std::mutex m;
  std::lock_guard<std::mutex> lock(m);
  fdds::TypeSupport type(static_cast<fdds::TopicDataType*>(ops.new_pubsub_type()));
  if (ros2) dds::make_ros2_wire_type(*type);
  if (!participant.find_type(type.get_type_name())) {
    if (type.register_type(&participant) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("cannot register DDS type " + type.get_type_name());
    }
  }
  if (auto* existing = participant.lookup_topicdescription(wire_name)) {
    // Declared topics (topics.h) cannot get here; two ad-hoc Topic<T> of one name can.
    if (existing->get_type_name() != type.get_type_name()) {
      throw std::logic_error("topic '" + wire_name + "' carries " + existing->get_type_name() +
                             ", not " + type.get_type_name());
    }
    return *static_cast<fdds::Topic*>(existing);
  }
  auto* topic = participant.create_topic(wire_name, type.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  if (!topic) throw std::runtime_error("cannot create DDS topic " + wire_name);
  return *topic;
}

}  // namespace

struct DdsBus::Impl {
  fdds::DomainParticipant* participant = nullptr;
  const dds::SecurePeers* secure_peers = nullptr;  // set under DDS Security: binds samples to senders
  fdds::Publisher* publisher = nullptr;
  fdds::Subscriber* subscriber = nullptr;
  fdds::WaitSet waitset;  // kWaitSet only
  DdsDelivery delivery = DdsDelivery::kWaitSet;

  struct ReaderState;
  // Fast DDS calls it on its own threads: on_data_available (kTransportThread
  // only) to deliver, on_subscription_matched to keep which participants'
  // writers the reader has matched (matched_writer_of()).
  struct TransportListener final : fdds::DataReaderListener {
    Impl* impl = nullptr;
    ReaderState* state = nullptr;
    void on_data_available(fdds::DataReader*) override { impl->deliver_on_transport_thread(); }
    void on_subscription_matched(fdds::DataReader*, const fdds::SubscriptionMatchedStatus& info) override;
  };
  struct ReaderState {
    fdds::Subscriber* subscriber = nullptr;  // the bus's, or the reader's own (a key's partition)
    fdds::DataReader* reader = nullptr;
    const TypeOps* ops = nullptr;
    detail::ErasedHandler handler;
    void* sample = nullptr;
    TransportListener listener;
    // Writers matched, by their participant's GUID prefix (a publication's
    // handle is its writer's GUID, prefix first).
    std::mutex matched_mutex;
    std::map<SampleOrigin, int> matched_writers;  // guarded by matched_mutex
  };
  // `readers` and `writers` need no lock of their own: only whoever holds the
  // bus touches them — the owner thread, or with kTransportThread a receive
  // thread while it holds `executor` (a handler may advertise or subscribe).
  // Fast DDS's callbacks reach only what the listener guards itself
  // (matched_writers) and `executor`'s try_lock. After ~DdsBus the ports
  // left are the owner's, and a receive thread no longer delivers (closed).
  std::vector<ReaderState*> readers;  // null = removed while spinning
  std::vector<fdds::DataWriter*> writers;  // for acknowledged()
  int spinning = 0;

  // kTransportThread. Whoever holds `executor` may run handlers and the
  // after-delivery step: the owner thread always, except while it waits in
  // spin_once(); then a receive thread may take it. A receive thread only
  // tries it — it never waits for the owner, so no Fast DDS lock it holds is
  // ever waited for by a thread that holds `executor` — and on failure leaves
  // the samples to the holder and wakes the owner.
  std::mutex executor;
  std::atomic<std::thread::id> holder{};
  std::function<void()> after_delivery;  // guarded by executor
  std::size_t delivered_on_transport = 0;  // guarded by executor
  bool closed = false;                     // guarded by executor: the bus is gone
  std::mutex wake_mutex;
  std::condition_variable wake;
  bool wake_pending = false;  // guarded by wake_mutex

  void lock_executor() {
    executor.lock();
    holder = std::this_thread::get_id();
  }
  void unlock_executor() {
    holder = std::thread::id();
    executor.unlock();
  }
  void wake_owner() {
    {
      std::lock_guard<std::mutex> lock(wake_mutex);
      wake_pending = true;
    }
    wake.notify_one();
  }
  void wait_for_wake(std::chrono::microseconds max_wait) {
    std::unique_lock<std::mutex> lock(wake_mutex);
    wake.wait_for(lock, max_wait, [this] { return wake_pending; });
    wake_pending = false;
  }

  // Takes every sample that has arrived, in reader order, and runs its
  // handler with the sender's origin; both delivery modes come through here.
  std::size_t deliver_all();
  void deliver_on_transport_thread();

  void compact() {
    if (spinning == 0) readers.erase(std::remove(readers.begin(), readers.end(), nullptr), readers.end());
  }

  // Ports share this state, so whichever of the bus and its ports goes last
  // deletes the DDS publisher and subscriber.
  ~Impl() {
    if (participant) {
      participant->delete_publisher(publisher);
      participant->delete_subscriber(subscriber);
    }
  }
};

void DdsBus::Impl::TransportListener::on_subscription_matched(fdds::DataReader*,
                                                              const fdds::SubscriptionMatchedStatus& info) {
  SampleOrigin writer;
  for (std::size_t i = 0; i < writer.prefix.size(); ++i)
    writer.prefix[i] = info.last_publication_handle.value[static_cast<unsigned>(i)];
  std::lock_guard<std::mutex> lock(state->matched_mutex);
  auto& count = state->matched_writers[writer];
  count += info.current_count_change;
  if (count <= 0) state->matched_writers.erase(writer);
}

std::size_t DdsBus::Impl::deliver_all() {
  std::size_t delivered = 0;
  ++spinning;
  fdds::SampleInfo info;
  for (std::size_t i = 0; i < readers.size(); ++i) {
    auto* state = readers[i];
    while (state && state->reader->take_next_sample(state->sample, &info) == ReturnCode_t::RETCODE_OK) {
      const auto& writer = info.sample_identity.writer_guid();
      if (info.valid_data && (!secure_peers || secure_peers->may_speak(writer, *state->ops, state->sample))) {
        SampleOrigin origin;
        std::copy(std::begin(writer.guidPrefix.value), std::end(writer.guidPrefix.value), origin.prefix.begin());
        state->handler(state->sample, origin);
        ++delivered;
      }
      state = readers[i];  // a handler may have dropped this reader
    }
  }
  --spinning;
  compact();
  return delivered;
}

void DdsBus::Impl::deliver_on_transport_thread() {
  // A write of the holder itself (to a reader of this process) calls back on
  // its own thread: the holder takes the samples in its next pass.
  if (holder.load() == std::this_thread::get_id() || !executor.try_lock()) {
    wake_owner();
    return;
  }
  holder = std::this_thread::get_id();
  std::size_t delivered = 0;
  if (!closed) {
    for (std::size_t n = deliver_all(); n > 0; n = deliver_all()) {
      delivered += n;
      if (after_delivery) after_delivery();
    }
    delivered_on_transport += delivered;
  }
  const bool owner_must_step = delivered > 0 && !after_delivery;
  unlock_executor();
  if (owner_must_step) wake_owner();
}

namespace {

class DdsWriter final : public detail::WriterImpl {
 public:
  // `publisher`: the bus's, or one of the writer's own (a key's partition), deleted with it.
  DdsWriter(std::shared_ptr<DdsBus::Impl> impl, fdds::Publisher* publisher, fdds::DataWriter* writer)
      : impl_(std::move(impl)), publisher_(publisher), writer_(writer) {
    impl_->writers.push_back(writer_);
  }
  ~DdsWriter() override {
    impl_->writers.erase(std::remove(impl_->writers.begin(), impl_->writers.end(), writer_), impl_->writers.end());
    publisher_->delete_datawriter(writer_);
    if (publisher_ != impl_->publisher) impl_->participant->delete_publisher(publisher_);
  }
  std::size_t matched_readers() const override {
    fdds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return static_cast<std::size_t>(status.current_count);
  }

  void write(const void* sample) override {
    if (!writer_->write(const_cast<void*>(sample))) {
      throw std::runtime_error("DDS write failed on " + writer_->get_topic()->get_name());
    }
  }

 private:
  std::shared_ptr<DdsBus::Impl> impl_;
  fdds::Publisher* publisher_;
  fdds::DataWriter* writer_;
};

class DdsReader final : public detail::ReaderImpl {
 public:
  DdsReader(std::shared_ptr<DdsBus::Impl> impl, std::unique_ptr<DdsBus::Impl::ReaderState> state)
      : impl_(std::move(impl)), state_(std::move(state)) {
    if (impl_->delivery == DdsDelivery::kWaitSet) {
      auto& condition = state_->reader->get_statuscondition();
      condition.set_enabled_statuses(fdds::StatusMask::data_available());
      impl_->waitset.attach_condition(condition);
    }
    impl_->readers.push_back(state_.get());
  }
  std::size_t matched_writers() const override {
    fdds::SubscriptionMatchedStatus status;
    state_->reader->get_subscription_matched_status(status);
    return static_cast<std::size_t>(status.current_count);
  }
  bool matched_writer_of(const SampleOrigin& origin) const override {
    std::lock_guard<std::mutex> lock(state_->matched_mutex);
    return state_->matched_writers.count(origin) > 0;
  }
  ~DdsReader() override {
    if (impl_->delivery == DdsDelivery::kWaitSet) {
      impl_->waitset.detach_condition(state_->reader->get_statuscondition());
    }
    state_->reader->set_listener(nullptr);
    for (auto& r : impl_->readers)
      if (r == state_.get()) r = nullptr;
    impl_->compact();
    state_->subscriber->delete_datareader(state_->reader);
    if (state_->subscriber != impl_->subscriber) impl_->participant->delete_subscriber(state_->subscriber);
    state_->ops->delete_sample(state_->sample);
  }

 private:
  std::shared_ptr<DdsBus::Impl> impl_;
  std::unique_ptr<DdsBus::Impl::ReaderState> state_;
};

}  // namespace

DdsBus::DdsBus(const DdsBusOptions& options) : options_(options), impl_(std::make_shared<Impl>()) {
  impl_->delivery = options.delivery;
  impl_->participant = &dds::participant_for(options.domain_id, options.transport, options.security, options.discovery);
  fdds::PublisherQos publisher_qos = fdds::PUBLISHER_QOS_DEFAULT;
  fdds::SubscriberQos subscriber_qos = fdds::SUBSCRIBER_QOS_DEFAULT;
  if (options.security.enabled()) {
    impl_->secure_peers = dynamic_cast<const dds::SecurePeers*>(impl_->participant->get_listener());
    publisher_qos.partition().push_back(options.security.identity.c_str());
    subscriber_qos.partition().push_back("*");
  }
  impl_->publisher = impl_->participant->create_publisher(publisher_qos);
  impl_->subscriber = impl_->participant->create_subscriber(subscriber_qos);
  if (!impl_->publisher || !impl_->subscriber) {
    throw std::runtime_error("cannot create DDS publisher/subscriber on domain " +
                             std::to_string(options.domain_id));
  }
  // The constructing thread owns the bus (dds_bus.h, DdsBusOptions::delivery).
  if (impl_->delivery == DdsDelivery::kTransportThread) impl_->lock_executor();
}

DdsBus::~DdsBus() {
  if (impl_->delivery != DdsDelivery::kTransportThread) return;
  // Ports may outlive the bus, but their handlers' components may not.
  impl_->closed = true;
  impl_->after_delivery = nullptr;
  impl_->unlock_executor();
}

std::vector<std::string> DdsBus::qos_mismatches() const {
  const auto* report = dynamic_cast<const dds::QosMismatchReport*>(impl_->participant->get_listener());
  return report ? report->messages() : std::vector<std::string>{};
}

std::string DdsBus::wire_topic_name(const std::string& topic) const {
  return options_.ros2_naming ? "rt/" + topic : topic;
}

// A key's writer publishes in the bus's own partition (none, or its identity
// under DDS Security) and in the key's, where only that key's readers read.
bool DdsBus::acknowledged() const {
  for (auto* w : impl_->writers)
    if (w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(0, 0)) != ReturnCode_t::RETCODE_OK) return false;
  return true;
}

std::shared_ptr<detail::WriterImpl> DdsBus::make_writer(const std::string& topic, const TypeOps& ops,
                                                        const TopicQos& qos, const std::string& key) {
  auto& t = topic_on(*impl_->participant, wire_topic_name(topic), ops, options_.ros2_naming);
  const char* profile = profile_for(qos, options_.ros2_naming);
  fdds::DataWriterQos writer_qos;
  if (impl_->publisher->get_datawriter_qos_from_profile(profile, writer_qos) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(std::string("no Fast DDS data writer profile ") + profile);
  }
  fdds::Publisher* publisher = impl_->publisher;
  if (!key.empty()) {
    // One instance, one sample in flight (lock-step): the profile's 100
    // preallocated payloads of the type's largest size (about 100 kB for a
    // SensorReading) would cost the world 10 MB, zeroed, per vehicle.
    writer_qos.resource_limits().allocated_samples = 1;
    fdds::PublisherQos publisher_qos = fdds::PUBLISHER_QOS_DEFAULT;
    publisher_qos.partition().push_back(options_.security.enabled() ? options_.security.identity.c_str() : "");
    publisher_qos.partition().push_back(dds::key_partition(key).c_str());
    publisher = impl_->participant->create_publisher(publisher_qos);
    if (!publisher) throw std::runtime_error("cannot create the DDS publisher of " + t.get_name() + " for " + key);
  }
  auto* writer = publisher->create_datawriter(&t, writer_qos);
  if (!writer) {
    if (publisher != impl_->publisher) impl_->participant->delete_publisher(publisher);
    throw std::runtime_error("cannot create DDS writer on " + t.get_name() + (key.empty() ? "" : " for " + key));
  }
  return std::make_shared<DdsWriter>(impl_, publisher, writer);
}

// A key's reader reads the key's partition alone (dds/key_partition.h).
std::shared_ptr<detail::ReaderImpl> DdsBus::make_reader(const std::string& topic,
                                                        const TypeOps& ops, const TopicQos& qos,
                                                        const std::string& key,
                                                        detail::ErasedHandler handler) {
  auto& t = topic_on(*impl_->participant, wire_topic_name(topic), ops, options_.ros2_naming);
  auto state = std::make_unique<Impl::ReaderState>();
  state->subscriber = impl_->subscriber;
  if (!key.empty()) {
    fdds::SubscriberQos subscriber_qos = fdds::SUBSCRIBER_QOS_DEFAULT;
    subscriber_qos.partition().push_back(dds::key_partition(key).c_str());
    state->subscriber = impl_->participant->create_subscriber(subscriber_qos);
    if (!state->subscriber) throw std::runtime_error("cannot create the DDS subscriber of " + t.get_name() + " for " + key);
  }
  const char* profile = profile_for(qos, options_.ros2_naming);
  fdds::DataReaderQos reader_qos;
  if (state->subscriber->get_datareader_qos_from_profile(profile, reader_qos) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(std::string("no Fast DDS data reader profile ") + profile);
  }
  // A key's reader hears one writer's lock-step samples: one preallocated
  // payload, as for the key's writer (make_writer), instead of 100.
  if (!key.empty()) reader_qos.resource_limits().allocated_samples = 1;
  const bool on_transport = impl_->delivery == DdsDelivery::kTransportThread;
  state->listener.impl = impl_.get();
  state->listener.state = state.get();
  state->reader = state->subscriber->create_datareader(
      &t, reader_qos, &state->listener,
      on_transport ? fdds::StatusMask::data_available() << fdds::StatusMask::subscription_matched()
                   : fdds::StatusMask::subscription_matched());
  if (!state->reader) {
    if (state->subscriber != impl_->subscriber) impl_->participant->delete_subscriber(state->subscriber);
    throw std::runtime_error("cannot create DDS reader on " + t.get_name() + (key.empty() ? "" : " for " + key));
  }
  state->ops = &ops;
  state->handler = std::move(handler);
  state->sample = ops.new_sample();
  return std::make_shared<DdsReader>(impl_, std::move(state));
}

void DdsBus::set_after_delivery(std::function<void()> after) {
  if (impl_->delivery == DdsDelivery::kTransportThread) impl_->after_delivery = std::move(after);
}

std::size_t DdsBus::spin_once(std::chrono::microseconds max_wait) {
  auto& impl = *impl_;
  if (impl.delivery == DdsDelivery::kTransportThread) {
    // Samples a receive thread could not take while this thread held the bus.
    std::size_t delivered = impl.deliver_all();
    if (delivered == 0 && max_wait.count() > 0) {
      impl.unlock_executor();
      impl.wait_for_wake(max_wait);
      impl.lock_executor();
      delivered = impl.deliver_all();
    }
    return delivered + std::exchange(impl.delivered_on_transport, 0);
  }
  if (max_wait.count() > 0) {
    fdds::ConditionSeq active;
    const auto us = max_wait.count();
    impl.waitset.wait(active, eprosima::fastrtps::Duration_t(static_cast<int32_t>(us / 1000000),
                                                            static_cast<uint32_t>((us % 1000000) * 1000)));
  }
  return impl.deliver_all();
}

}  // namespace plume::components
