#include "daemon/telemetry/detail/endpoint.h"

#include <dds/dds.h>

#include <chrono>
#include <stdexcept>
#include <string>

namespace strider::dds::detail {
namespace {

// Keeps a dds_qos_t for the duration of entity creation.
struct Qos {
  dds_qos_t* q = dds_create_qos();
  ~Qos() { dds_delete_qos(q); }
};

// Reliable (Cyclone's default max_blocking_time, 100 ms, bounds a blocked write) or best
// effort, keep-all or keep-last N, with the given durability.
void set_qos(dds_qos_t* q, const TopicQos& t) {
  if (t.reliable)
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(100));
  else
    dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
  if (t.keep_last > 0)
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, t.keep_last);
  else
    dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
  if (t.durability == Durability::kTransientLocal) {
    dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
    // What the writer keeps for late joiners is the durability-service history (Cyclone's
    // default: keep-last 1), not the writer history: keep all of it too.
    dds_qset_durability_service(q, 0, DDS_HISTORY_KEEP_ALL, 0, DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED,
                                DDS_LENGTH_UNLIMITED);
  } else {
    dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  }
}

[[noreturn]] void fail(const char* what, const char* topic, dds_return_t rc) {
  throw std::runtime_error(std::string("strider::dds: ") + what + " for topic '" + topic + "' failed: " +
                           dds_strretcode(rc));
}

using CreateFn = dds_entity_t (*)(dds_entity_t, dds_entity_t, const dds_qos_t*, const dds_listener_t*);

// A topic and, on it, the entity `create` makes (dds_create_writer or dds_create_reader), both
// with the strider QoS. Throws naming the topic; nothing is left behind on failure.
void create_endpoint(dds_entity_t participant, const dds_topic_descriptor_t& type, const char* topic,
                     const TopicQos& topic_qos, CreateFn create, const char* create_name, std::int32_t& topic_out,
                     std::int32_t& entity_out) {
  Qos qos;
  set_qos(qos.q, topic_qos);
  const dds_entity_t t = dds_create_topic(participant, &type, topic, qos.q, nullptr);
  if (t < 0) fail("dds_create_topic", topic, t);
  const dds_entity_t e = create(participant, t, qos.q, nullptr);
  if (e < 0) {
    dds_delete(t);
    fail(create_name, topic, e);
  }
  topic_out = t;
  entity_out = e;
}

dds_duration_t to_duration(double seconds) {
  if (!(seconds > 0.0)) return 0;
  if (seconds > 1e6) return DDS_INFINITY;
  return static_cast<dds_duration_t>(seconds * 1e9);
}

// Waits until count(entity) >= n, woken by `status` (a *_MATCHED_STATUS) on the entity.
template <class Count>
bool wait_matched(dds_entity_t entity, uint32_t status, int n, double timeout_s, Count count) {
  if (count() >= n) return true;
  // The waitset wakes on any enabled status of the entity; with DATA_AVAILABLE enabled, unread
  // data would make this loop spin. These entities are private to strider_dds (no listeners,
  // no other waitsets), so their mask is exactly the matched status.
  if (dds_set_status_mask(entity, status) < 0) return false;
  const dds_entity_t ws = dds_create_waitset(dds_get_participant(entity));
  if (ws < 0) return false;
  bool ok = dds_waitset_attach(ws, entity, entity) == DDS_RETCODE_OK;
  const double capped_s = timeout_s < 1e6 ? timeout_s : 1e6;  // keeps the deadline arithmetic finite
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::nanoseconds(to_duration(capped_s));
  while (ok) {
    if (count() >= n) break;  // reading the status also resets its trigger
    const auto left = deadline - std::chrono::steady_clock::now();
    if (left <= std::chrono::nanoseconds(0)) {
      ok = false;
      break;
    }
    if (dds_waitset_wait(ws, nullptr, 0, std::chrono::duration_cast<std::chrono::nanoseconds>(left).count()) < 0)
      ok = false;
  }
  dds_delete(ws);
  return ok;
}

}  // namespace

// ---- writer -------------------------------------------------------------------

WriterEndpoint::WriterEndpoint(std::int32_t participant, const dds_topic_descriptor& type, const char* topic,
                               TopicQos qos) {
  create_endpoint(participant, type, topic, qos, dds_create_writer, "dds_create_writer", topic_, writer_);
}

WriterEndpoint::~WriterEndpoint() {
  dds_delete(writer_);
  dds_delete(topic_);
}

bool WriterEndpoint::write(const void* sample) { return dds_write(writer_, sample) == DDS_RETCODE_OK; }

int WriterEndpoint::matched_readers() const {
  dds_publication_matched_status_t st;
  if (dds_get_publication_matched_status(writer_, &st) < 0) return -1;
  return static_cast<int>(st.current_count);
}

bool WriterEndpoint::wait_for_readers(int n, double timeout_s) {
  return wait_matched(writer_, DDS_PUBLICATION_MATCHED_STATUS, n, timeout_s, [this] { return matched_readers(); });
}

bool WriterEndpoint::wait_for_acks(double timeout_s) {
  return dds_wait_for_acks(writer_, to_duration(timeout_s)) == DDS_RETCODE_OK;
}

// ---- reader -------------------------------------------------------------------

ReaderEndpoint::ReaderEndpoint(std::int32_t participant, const dds_topic_descriptor& type, const char* topic,
                               TopicQos qos, int batch)
    : batch_(batch < 1 ? 1 : batch),
      sample_size_(type.m_size),
      samples_(new unsigned char[static_cast<std::size_t>(batch_) * type.m_size]()),
      sample_ptrs_(new void*[static_cast<std::size_t>(batch_)]),
      infos_(new dds_sample_info_t[static_cast<std::size_t>(batch_)]()) {
  // Fixed-size types only (strider.idl has no unbounded strings or sequences): dds_take then
  // copies into this storage and never frees or reallocates member pointers in it.
  for (int i = 0; i < batch_; ++i) sample_ptrs_[i] = samples_.get() + static_cast<std::size_t>(i) * sample_size_;
  create_endpoint(participant, type, topic, qos, dds_create_reader, "dds_create_reader", topic_, reader_);
}

ReaderEndpoint::~ReaderEndpoint() {
  if (data_waitset_ > 0) dds_delete(data_waitset_);
  dds_delete(reader_);
  dds_delete(topic_);
}

int ReaderEndpoint::take_batch(int max) {
  const int n = max < batch_ ? max : batch_;
  if (n <= 0) return 0;
  const dds_return_t got =
      dds_take(reader_, sample_ptrs_.get(), infos_.get(), static_cast<size_t>(n), static_cast<uint32_t>(n));
  return got < 0 ? -1 : static_cast<int>(got);
}

bool ReaderEndpoint::valid(int i) const { return infos_[i].valid_data; }

int ReaderEndpoint::matched_writers() const {
  dds_subscription_matched_status_t st;
  if (dds_get_subscription_matched_status(reader_, &st) < 0) return -1;
  return static_cast<int>(st.current_count);
}

bool ReaderEndpoint::wait_for_writers(int n, double timeout_s) {
  return wait_matched(reader_, DDS_SUBSCRIPTION_MATCHED_STATUS, n, timeout_s, [this] { return matched_writers(); });
}

bool ReaderEndpoint::wait_for_data(double timeout_s) {
  if (data_waitset_ <= 0) {
    const dds_entity_t cond = dds_create_readcondition(reader_, DDS_ANY_STATE);
    if (cond < 0) return false;
    const dds_entity_t ws = dds_create_waitset(dds_get_participant(reader_));
    if (ws < 0 || dds_waitset_attach(ws, cond, reader_) != DDS_RETCODE_OK) {
      if (ws > 0) dds_delete(ws);
      dds_delete(cond);
      return false;
    }
    data_waitset_ = ws;  // the condition belongs to the reader and goes with it
  }
  return dds_waitset_wait(data_waitset_, nullptr, 0, to_duration(timeout_s)) > 0;
}

}  // namespace strider::dds::detail
