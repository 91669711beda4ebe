#pragma once
// A bus carries typed samples between components. Components see only
// Publisher<T> / Subscriber<T> ports; which bus is underneath (in-process or
// Fast DDS) is chosen at deploy time and never changes their code.
//
// Delivery contract shared by both buses:
//  * handlers run one at a time, never beside the owner thread's own work
//    (inside publish() on the in-process bus; inside spin_once() on the Fast
//    DDS bus — on the calling thread, or on Fast DDS's receive thread while
//    the caller waits there, DdsDelivery::kTransportThread);
//  * samples of one writer reach a reader in publication order;
//  * a Durability::kTransientLocal writer's last sample reaches readers that
//    join later.

#include <chrono>
#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "components/message_types.h"
#include "components/qos.h"
#include "components/sample_origin.h"
#include "components/topic.h"

namespace plume::components {

namespace detail {
class WriterImpl {
 public:
  virtual ~WriterImpl() = default;
  virtual void write(const void* sample) = 0;
  virtual std::size_t matched_readers() const = 0;
};
class ReaderImpl {
 public:
  virtual ~ReaderImpl() = default;
  virtual std::size_t matched_writers() const = 0;
  virtual bool matched_writer_of(const SampleOrigin& origin) const = 0;
};
using ErasedHandler = std::function<void(const void* sample, const SampleOrigin& origin)>;
}  // namespace detail

template <class T>
class Publisher {
 public:
  Publisher() = default;
  void publish(const T& sample) { impl_->write(&sample); }
  // Readers currently matched (on DDS: discovered and matched by QoS). A
  // volatile sample published before a reader matched never reaches it.
  std::size_t matched_readers() const { return impl_->matched_readers(); }
  explicit operator bool() const { return impl_ != nullptr; }

 private:
  friend class Bus;
  explicit Publisher(std::shared_ptr<detail::WriterImpl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<detail::WriterImpl> impl_;
};

// Holding the Subscriber keeps the subscription alive; dropping it unsubscribes.
template <class T>
class Subscriber {
 public:
  Subscriber() = default;
  explicit operator bool() const { return impl_ != nullptr; }
  // Writers currently matched. On DDS discovery is per side: a writer that
  // has matched this reader may still see its samples dropped until this
  // side has matched it too, so a listener that must miss nothing waits here.
  std::size_t matched_writers() const { return impl_->matched_writers(); }
  // This reader has matched a writer of the sender `origin` (on the
  // in-process bus: any writer; delivery needs no discovery). Counting
  // writers is not enough where strangers may write too.
  bool matched_writer_of(const SampleOrigin& origin) const { return impl_->matched_writer_of(origin); }

 private:
  friend class Bus;
  explicit Subscriber(std::shared_ptr<detail::ReaderImpl> impl) : impl_(std::move(impl)) {}
  std::shared_ptr<detail::ReaderImpl> impl_;
};

class Bus {
 public:
  virtual ~Bus() = default;

  // Ports take their message type and QoS from the topic (components/topics.h),
  // so both ends of a topic agree by construction.
  template <class T>
  Publisher<T> advertise(const Topic<T>& topic) {
    return advertise_to_key(topic, std::string());
  }

  // advertise() for the samples of one key only — those whose first member,
  // every keyed topic's key (idl/README.md), is `key` (empty: any). Readers
  // of every key (subscribe) get them as from advertise(); a reader of one
  // key (subscribe_to_key) gets them only if it is this key's. The in-process
  // bus delivers them to every reader; on Fast DDS the writer publishes in the
  // key's partition, which only that key's readers read, so no other key's
  // reader is ever sent them (dds/key_partition.h).
  template <class T>
  Publisher<T> advertise_to_key(const Topic<T>& topic, const std::string& key) {
    return Publisher<T>(make_writer(topic.name, type_ops<T>(), topic.qos, key));
  }

  // `handler(const T&)` or `handler(const T&, const SampleOrigin&)` is
  // called for every sample; the references are valid only during the call.
  // The second form is for handlers that bind what a sample speaks for to
  // who sent it.
  template <class T, class Handler>
  Subscriber<T> subscribe(const Topic<T>& topic, Handler&& handler) {
    return subscribe_to_key(topic, std::string(), std::forward<Handler>(handler));
  }

  // subscribe() for a reader that needs the samples of one key only: what
  // writers advertised for that key (advertise_to_key) publish (empty key:
  // every sample of every writer). A bus may still deliver other keys'
  // samples (the in-process bus delivers all, and a peer may write anything
  // in a key's partition), so the handler keeps its own check; what Fast DDS
  // gains is that such a reader matches only that key's writers, so the
  // others' samples never travel to it (dds/key_partition.h). On Fast DDS it
  // does not match writers of the plain advertise().
  template <class T, class Handler>
  Subscriber<T> subscribe_to_key(const Topic<T>& topic, const std::string& key, Handler&& handler) {
    using H = std::decay_t<Handler>;
    constexpr bool with_origin = std::is_invocable_v<const H&, const T&, const SampleOrigin&>;
    static_assert(with_origin || std::is_invocable_v<const H&, const T&>,
                  "the handler must accept the topic's message type");
    detail::ErasedHandler erased = [h = std::forward<Handler>(handler)](const void* sample,
                                                                         const SampleOrigin& origin) {
      if constexpr (with_origin) {
        h(*static_cast<const T*>(sample), origin);
      } else {
        (void)origin;
        h(*static_cast<const T*>(sample));
      }
    };
    return Subscriber<T>(make_reader(topic.name, type_ops<T>(), topic.qos, key, std::move(erased)));
  }

  // The bus a component named `name` should use. On the in-process bus: a
  // view of the same topics whose writers carry an origin of their own, the
  // same for the same name, so origin checks run in-process as over DDS. On
  // Fast DDS the origin is the process's participant: the bus itself.
  virtual Bus& participant(const std::string& name) {
    (void)name;
    return *this;
  }

  // Runs the handlers of samples that have arrived. Waits at most
  // `max_wait` for the first one. Returns how many ran.
  virtual std::size_t spin_once(std::chrono::microseconds max_wait) = 0;

  // Work to run right after a delivery's handlers, under the same one-at-a-
  // time guarantee: the executor's step() of its components, so that a bus
  // delivering on a transport thread publishes what step() answers without
  // waking the owner thread first. Empty: none. A bus whose handlers run on
  // the owner thread ignores it (the owner steps after spin_once anyway).
  virtual void set_after_delivery(std::function<void()> after) { (void)after; }

  // True once every reader matched by this bus's writers has acknowledged
  // every sample they wrote: a process that leaves earlier takes with it
  // what a lagging reader still had to get repaired from the writers'
  // history. The in-process bus delivers inside publish(): always true.
  virtual bool acknowledged() const { return true; }

  virtual std::string_view kind() const = 0;

 protected:
  virtual std::shared_ptr<detail::WriterImpl> make_writer(const std::string& topic,
                                                          const TypeOps& ops,
                                                          const TopicQos& qos,
                                                          const std::string& key) = 0;
  virtual std::shared_ptr<detail::ReaderImpl> make_reader(const std::string& topic,
                                                          const TypeOps& ops,
                                                          const TopicQos& qos,
                                                          const std::string& key,
                                                          detail::ErasedHandler handler) = 0;
};

}  // namespace plume::components
