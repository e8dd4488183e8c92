#pragma once
// DdsDomain: one Cyclone DDS domain and this process's participant in it (RAII).
// Writers and readers (topics.h) are created on it; destroy them before it.
#include <cstdint>

#include "daemon/telemetry/dds_settings.h"

namespace strider::dds {

/// The DDS domain (configured from DdsSettings::config_file) and one participant. Set-up only.
/// At most one DdsDomain per domain id and process: the configuration belongs to the domain.
class DdsDomain {
 public:
  /// Creates the domain from settings.config_file (its XML contents, so CYCLONEDDS_URI plays no
  /// part), or from Cyclone's default / CYCLONEDDS_URI when config_file is empty, then a
  /// participant. Throws std::runtime_error naming the file and Cyclone's return code.
  explicit DdsDomain(const DdsSettings& settings);
  /// Deletes the participant (and every entity still on it) and the domain.
  ~DdsDomain();
  DdsDomain(const DdsDomain&) = delete;
  DdsDomain& operator=(const DdsDomain&) = delete;

  /// Cyclone participant handle (dds_entity_t) on which topics, writers and readers are made.
  std::int32_t participant() const { return participant_; }
  int domain_id() const { return domain_id_; }

 private:
  int domain_id_;
  std::int32_t domain_ = 0;       ///< explicit domain entity; 0 when Cyclone created it implicitly
  std::int32_t participant_ = 0;
};

}  // namespace strider::dds
