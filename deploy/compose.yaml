# One placegraphd and three simulated robots (robot 3 on Cyclone DDS), each its own container, all
# in one network namespace that holds only loopback (no host network): the layout
# tests/deploy/container_fleet_test.py runs as a podman pod. The `network` service holds the
# namespace, as a pod's infra container does, so placegraphd can restart without the robots
# losing their network. The loopback profiles confine DDS to it.
#   docker compose -f deploy/compose.yaml up --build        (or podman-compose)
#   docker compose -f deploy/compose.yaml run --rm cli status
services:
  network:
    image: placegraph
    build: {context: .., dockerfile: deploy/Containerfile}
    network_mode: none
    entrypoint: ["sleep", "infinity"]
    healthcheck: {disable: true}
  placegraphd:
    image: placegraph
    network_mode: service:network
    depends_on: [network]
    environment: &dds
      FASTRTPS_DEFAULT_PROFILES_FILE: /etc/placegraph/dds/fastdds_loopback.xml
      CYCLONEDDS_URI: file:///etc/placegraph/dds/cyclonedds_loopback.xml
      PLACEGRAPH_LOOPBACK_ONLY: "1"
    volumes: [placegraph-data:/var/lib/placegraph]
    command: ["placegraphd", "--config", "/etc/placegraph/placegraphd.conf", "--auto-create-maps"]
    restart: on-failure
  robot-1: &robot
    image: placegraph
    network_mode: service:network
    depends_on: [placegraphd]
    environment: *dds
    healthcheck: {disable: true}
    command: ["placegraph-sim", "--robots", "1", "--seed", "1", "--map", "fleet-1", "--rate", "10"]
  robot-2:
    <<: *robot
    command: ["placegraph-sim", "--robots", "1", "--seed", "2", "--map", "fleet-2", "--rate", "10"]
  robot-3:
    <<: *robot
    environment:
      <<: *dds
      PLACEGRAPH_DDS: cyclonedds
    command: ["placegraph-sim", "--robots", "1", "--seed", "3", "--map", "fleet-3", "--rate", "10"]
  cli:
    image: placegraph
    network_mode: service:network
    environment: *dds
    healthcheck: {disable: true}
    profiles: [tools]
    entrypoint: ["/usr/local/bin/placegraph-entrypoint", "placegraph"]
volumes:
  placegraph-data: {}
