# One placegraphd and three simulated robots on one host network (DDS discovery needs it).
#   docker compose -f deploy/compose.yaml up
services:
  placegraphd:
    build: {context: .., dockerfile: deploy/Dockerfile}
    network_mode: host
    volumes: [placegraph-data:/var/lib/placegraph]
    command: ["--config", "/etc/placegraph/placegraphd.conf", "--auto-create-maps"]
  robots:
    build: {context: .., dockerfile: deploy/Dockerfile}
    network_mode: host
    depends_on: [placegraphd]
    entrypoint: ["/usr/local/bin/placegraph-sim", "--robots", "3", "--map", "demo-building"]
volumes:
  placegraph-data: {}
