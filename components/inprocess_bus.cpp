#include "components/inprocess_bus.h"

#include <stdexcept>
#include <vector>

namespace plume::components {

struct InProcessBus::Topic {
  const TypeOps* ops = nullptr;
  std::string name;
  // Readers in subscription order; a null entry is a reader that left
  // (compacted when no delivery is running, so nested publishes stay safe).
  std::vector<const detail::ErasedHandler*> readers;
  int delivering = 0;
  bool has_holes = false;
  std::size_t writers = 0;
  // The last sample of a transient-local writer, for late readers.
  std::unique_ptr<void, void (*)(void*)> latched{nullptr, [](void*) {}};
  SampleOrigin latched_origin;

  void compact() {
    if (delivering > 0 || !has_holes) return;
    std::vector<const detail::ErasedHandler*> kept;
    for (auto* r : readers)
      if (r) kept.push_back(r);
    readers.swap(kept);
    has_holes = false;
  }
};

namespace {

class Writer final : public detail::WriterImpl {
 public:
  Writer(std::shared_ptr<InProcessBus::Topic> topic, bool latched, const SampleOrigin& origin)
      : topic_(std::move(topic)), latched_(latched), origin_(origin) {
    ++topic_->writers;
  }
  ~Writer() override { --topic_->writers; }

  void write(const void* sample) override {
    auto& t = *topic_;
    if (latched_) {
      if (!t.latched) t.latched = {t.ops->new_sample(), t.ops->delete_sample};
      t.ops->copy_sample(t.latched.get(), sample);
      t.latched_origin = origin_;
    }
    ++t.delivering;
    // Index loop: a handler may subscribe (append) while we deliver.
    for (std::size_t i = 0; i < t.readers.size(); ++i) {
      if (const auto* handler = t.readers[i]) (*handler)(sample, origin_);
    }
    --t.delivering;
    t.compact();
  }

  std::size_t matched_readers() const override {
    std::size_t n = 0;
    for (const auto* r : topic_->readers) n += r != nullptr;
    return n;
  }

 private:
  std::shared_ptr<InProcessBus::Topic> topic_;
  bool latched_;
  SampleOrigin origin_;
};

class Reader final : public detail::ReaderImpl {
 public:
  Reader(std::shared_ptr<InProcessBus::Topic> topic, detail::ErasedHandler handler)
      : topic_(std::move(topic)), handler_(std::move(handler)) {
    topic_->readers.push_back(&handler_);
    if (topic_->latched) handler_(topic_->latched.get(), topic_->latched_origin);
  }
  std::size_t matched_writers() const override { return topic_->writers; }
  bool matched_writer_of(const SampleOrigin&) const override { return topic_->writers > 0; }
  ~Reader() override {
    for (auto& r : topic_->readers)
      if (r == &handler_) r = nullptr;
    topic_->has_holes = true;
    topic_->compact();
  }

 private:
  std::shared_ptr<InProcessBus::Topic> topic_;
  detail::ErasedHandler handler_;
};

}  // namespace

struct InProcessBus::Shared {
  std::map<std::string, std::shared_ptr<Topic>> topics;
  std::map<std::string, std::unique_ptr<InProcessBus>> views;  // participant(name)
};

InProcessBus::InProcessBus() : owned_(std::make_unique<Shared>()), shared_(owned_.get()) {}
InProcessBus::InProcessBus(Shared* shared, SampleOrigin origin) : shared_(shared), origin_(origin) {}
InProcessBus::~InProcessBus() = default;

Bus& InProcessBus::participant(const std::string& name) {
  auto& view = shared_->views[name];
  if (!view) {
    SampleOrigin origin;
    const std::size_t n = shared_->views.size();  // 1 for the first view: the bus itself is 0
    for (std::size_t i = 0; i < sizeof n; ++i) origin.prefix[origin.prefix.size() - 1 - i] = static_cast<std::uint8_t>(n >> (8 * i));
    view.reset(new InProcessBus(shared_, origin));
  }
  return *view;
}

std::shared_ptr<InProcessBus::Topic> InProcessBus::topic_for(const std::string& name,
                                                             const TypeOps& ops) {
  auto& slot = shared_->topics[name];
  if (!slot) {
    slot = std::make_shared<Topic>();
    slot->ops = &ops;
    slot->name = name;
  } else if (slot->ops->type != ops.type) {
    // Declared topics (topics.h) cannot get here; two ad-hoc Topic<T> of one name can.
    throw std::logic_error("topic '" + name + "' carries " + slot->ops->type_name +
                           ", not " + ops.type_name);
  }
  return slot;
}

std::shared_ptr<detail::WriterImpl> InProcessBus::make_writer(const std::string& topic,
                                                              const TypeOps& ops,
                                                              const TopicQos& qos,
                                                              const std::string& /*key: every reader gets it*/) {
  return std::make_shared<Writer>(topic_for(topic, ops), qos.durability == Durability::kTransientLocal, origin_);
}

std::shared_ptr<detail::ReaderImpl> InProcessBus::make_reader(const std::string& topic,
                                                              const TypeOps& ops,
                                                              const TopicQos&,
                                                              const std::string& /*key: every sample is delivered*/,
                                                              detail::ErasedHandler handler) {
  return std::make_shared<Reader>(topic_for(topic, ops), std::move(handler));
}

}  // namespace plume::components
