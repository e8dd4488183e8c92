<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS 0.10 configuration: loopback only, for tests, SIL/HIL on one host
  and the demo. Loaded by strider::dds::DdsDomain (DdsSettings::config_file), so
  no process depends on CYCLONEDDS_URI. The domain id comes from the caller
  (id="any").

  - Interfaces: lo only; nothing is sent on eth0 or any other interface.
  - No multicast (lo has none, and SPDP must not go to 239.255.0.1): discovery
    is unicast to the peer 127.0.0.1, probing participant indices
    0..MaxAutoParticipantIndex.
  - ParticipantIndex auto with MaxAutoParticipantIndex 20: up to 20 processes
    per domain (indices 0..19; measured: the 21st fails with "Failed to find a
    free participant index"), i.e. the daemon, a scenario runner, the plant and
    a dozen monitors, recorders or test processes. Ports per index i:
    7400 + 250 * domain_id + 10 + 2 * i (discovery) and + 11 + 2 * i (data).
  - Checked with tcpdump on eth0 and lo during test_dds and 12 concurrent
    participants: no packet on eth0, every packet 127.0.0.1 -> 127.0.0.1.
    Receive sockets are bound to 0.0.0.0 (Cyclone 0.10 has no bind option);
    only sending is confined to lo.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
