<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Cyclone DDS 0.10 configuration that confines every placegraph participant to the loopback
  interface, the counterpart of fastdds_loopback.xml. Selected with
  CYCLONEDDS_URI=file://<repository>/deploy/dds/cyclonedds_loopback.xml by tests (placegraph_add_test),
  the demo and benchmarks (deploy/loopback-netns.sh); with PLACEGRAPH_LOOPBACK_ONLY=1 the transport
  refuses to start unless CYCLONEDDS_URI names lo, multicast off and loopback peers only
  (service/transport/cyclonedds/loopback_guard.h).

  Why each piece is here:
   * NetworkInterface lo: Cyclone otherwise picks the first multicast-capable interface itself;
   * AllowMulticast false: no SPDP multicast, discovery is unicast to the peers below;
   * Peer 127.0.0.1 without a port: Cyclone probes the unicast discovery port of every participant
     index 0..MaxAutoParticipantIndex on it. Fast DDS uses the same port formula (participant id =
     index), so Cyclone finds the Fast DDS participants on loopback and they find it (Fast DDS
     probes ids 0..31, maxInitialPeersRange in fastdds_loopback.xml);
   * ParticipantIndex auto: each process takes the first free index (Cyclone has one per process,
     Fast DDS one per participant; both take the first free port), so every process has its own
     unicast port and the peers above reach it; 20 is ample for a daemon, robots, CLI and tests on
     one domain.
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
