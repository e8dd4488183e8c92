<?xml version="1.0" encoding="UTF-8"?>
<!--
  EXAMPLE ONLY - NOT USED BY ANY TEST OR BY THE DEMO (they use config/dds/loopback.xml).

  Cyclone DDS 0.10 configuration for watching / driving the robot from another machine
  on the robot's wired network (docs/telemetry.md, "From another machine"). Copy it, put
  in the robot's and the operator machines' interface name and addresses, and give the
  same file to striderd (striderd.yaml dds.config) and to strider-monitor (dds-config).

  - Interfaces: the one wired interface facing the operator network (here eth0); DDS
    traffic stays off Wi-Fi / other interfaces. Use the name `ip -br link` shows.
  - No multicast (many managed switches and Wi-Fi bridges drop or flood it): discovery is
    unicast to the listed peers, each probing participant indices 0..MaxAutoParticipantIndex.
    List every host that runs a DDS participant (the robot and each operator machine).
  - Firewall: allow UDP 7400 + 250 * domain_id + 10 .. + 11 + 2 * MaxAutoParticipantIndex
    between those hosts (domain 0: 7410-7451).
  - strider/state is best effort: on a lossy link a monitor shows fewer samples, the
    robot is not slowed. strider/command and strider/faults are reliable.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="eth0"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>20</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="192.168.10.2"/>   <!-- the robot (striderd) -->
        <Peer address="192.168.10.20"/>  <!-- operator laptop (strider-monitor) -->
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
