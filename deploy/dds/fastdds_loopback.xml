<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS 2.9 profile that confines every placegraph participant to the loopback interface.
  Loaded through FASTRTPS_DEFAULT_PROFILES_FILE by tests, the demo and benchmarks; the transport
  refuses to start without it when PLACEGRAPH_LOOPBACK_ONLY=1 (service/transport/fastdds/loopback_guard.h).

  Why each piece is here:
   * the builtin transports (UDPv4 on every interface, shared memory) are switched off and one
     UDPv4 transport whitelisted to 127.0.0.1 replaces them;
   * maxInitialPeersRange 32: each initial peer is probed on the ports of participant ids 0..31,
     the default of 4 is too few for three robots, the daemon, the CLI and a test on one domain;
   * the metatraffic unicast locator on 127.0.0.1 (port 0: Fast DDS picks the well-known port of
     the domain and participant id) stops the participant from joining the discovery multicast
     group, so discovery is unicast to the initial peers on 127.0.0.1 only;
   * intra-process delivery off: two participants of one process (tests) talk over the same UDP
     path as separate processes do, and a publisher never runs a subscriber's handler on its own
     thread (which could deadlock handlers that publish in turn).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <library_settings>
      <intraprocess_delivery>OFF</intraprocess_delivery>
    </library_settings>

    <transport_descriptors>
      <transport_descriptor>
        <transport_id>placegraph_loopback_udpv4</transport_id>
        <type>UDPv4</type>
        <maxInitialPeersRange>32</maxInitialPeersRange>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="placegraph_loopback" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>placegraph_loopback_udpv4</transport_id>
        </userTransports>
        <builtin>
          <!-- A participant answers a newcomer's announcement only at its next periodic one
               (measured: CLI calls took ~3 s, the 2.9 default period, one time in two);
               a 250 ms period keeps every CLI call and test start well under a second.
               placegraphd itself announces every 50 ms (TransportOptions::announcement_period,
               set in code): a new CLI waits for the daemon's announcement, robots keep 250 ms. -->
          <discovery_config>
            <!-- Peers drop a participant that stopped announcing after this long (2.9 default:
                 20 s). A placegraphd killed -9 stays matched to every robot's writers until
                 then, and they keep sending to its readers too: with kills every 20 s a
                 restarted daemon fell behind 20 robots (28 keyframes/s acknowledged against
                 100/s); with 5 s (20 announcements) every restart caught up in 8-15 s (92/s).
                 Measured with bench/faults (kill scenario). -->
            <leaseDuration>
              <sec>5</sec>
              <nanosec>0</nanosec>
            </leaseDuration>
            <leaseAnnouncement>
              <sec>0</sec>
              <nanosec>250000000</nanosec>
            </leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
