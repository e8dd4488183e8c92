#pragma once
// Internal to strider_dds: a topic with one writer or one reader on it, with the topic's QoS
// (TopicQos), the type given by idlc's topic descriptor. TopicWriter / TopicReader (topic_writer.h,
// topic_reader.h) convert between the plain C++ messages and idlc's C structs.
#include <cstddef>
#include <cstdint>
#include <memory>

struct dds_topic_descriptor;  // Cyclone, dds/ddsc/dds_public_impl.h
struct dds_sample_info;       // Cyclone, dds/dds.h

namespace strider::dds::detail {

enum class Durability { kVolatile, kTransientLocal };

/// QoS of a strider topic: commands and faults reliable keep-all; state, controller and
/// timing best effort keep-last 1 (a slow reader loses samples, never slows the writer).
struct TopicQos {
  bool reliable = true;
  int keep_last = 0;  ///< history depth; 0 = keep all
  Durability durability = Durability::kVolatile;
};

/// Topic + data writer. Set-up calls throw std::runtime_error; write / wait never throw.
class WriterEndpoint {
 public:
  WriterEndpoint(std::int32_t participant, const dds_topic_descriptor& type, const char* topic, TopicQos qos);
  ~WriterEndpoint();
  WriterEndpoint(const WriterEndpoint&) = delete;
  WriterEndpoint& operator=(const WriterEndpoint&) = delete;

  /// Publishes one idlc C sample; false on a DDS error (e.g. blocked past max_blocking_time).
  bool write(const void* sample);
  /// Waits until at least n readers are matched; false on timeout.
  bool wait_for_readers(int n, double timeout_s);
  /// Readers currently matched (publication matched status); -1 on a DDS error.
  int matched_readers() const;
  /// Waits until every matched reader acknowledged everything written; false on timeout.
  bool wait_for_acks(double timeout_s);

 private:
  std::int32_t topic_ = 0;
  std::int32_t writer_ = 0;
};

/// Topic + data reader with a preallocated batch of idlc C samples (fixed-size types only:
/// no pointer members, so dds_take copies into the batch without allocating samples).
class ReaderEndpoint {
 public:
  /// qos.keep_last is the reader's own history depth (a recorder may keep more than the writer).
  ReaderEndpoint(std::int32_t participant, const dds_topic_descriptor& type, const char* topic, TopicQos qos,
                 int batch);
  ~ReaderEndpoint();
  ReaderEndpoint(const ReaderEndpoint&) = delete;
  ReaderEndpoint& operator=(const ReaderEndpoint&) = delete;

  int batch() const { return batch_; }
  /// Takes up to min(max, batch()) samples (valid and invalid, in order) into the batch;
  /// returns the number taken, -1 on a DDS error. Never blocks.
  int take_batch(int max);
  /// After take_batch: sample i carries data (not just an instance-state change).
  bool valid(int i) const;
  /// After take_batch: sample i as idlc's C struct.
  const void* sample(int i) const { return samples_.get() + static_cast<std::size_t>(i) * sample_size_; }

  /// Waits until at least n writers are matched; false on timeout.
  bool wait_for_writers(int n, double timeout_s);
  /// Writers currently matched (subscription matched status); -1 on a DDS error.
  int matched_writers() const;
  /// Blocks until a sample is available to take (or timeout_s); false on timeout or error.
  /// The waitset is made at the first call (tools only; not for a real-time thread).
  bool wait_for_data(double timeout_s);

 private:
  std::int32_t topic_ = 0;
  std::int32_t reader_ = 0;
  std::int32_t data_waitset_ = 0;  ///< waitset on a read condition (any sample), lazily made
  int batch_;
  std::size_t sample_size_;
  std::unique_ptr<unsigned char[]> samples_;  ///< batch_ samples, each sample_size_ bytes
  std::unique_ptr<void*[]> sample_ptrs_;      ///< dds_take's buffer array into samples_
  std::unique_ptr<dds_sample_info[]> infos_;
};

}  // namespace strider::dds::detail
