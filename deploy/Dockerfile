# placegraphd in a container (Debian 12, the same packages deploy/install-deps.sh installs).
#   docker build -f deploy/Dockerfile -t placegraph .
FROM debian:12 AS build
WORKDIR /src
COPY . .
RUN deploy/install-deps.sh && cmake --preset default -DPLACEGRAPH_BUILD_TESTS=OFF \
      -DPLACEGRAPH_BUILD_BENCH=OFF -DCMAKE_C_COMPILER_LAUNCHER= -DCMAKE_CXX_COMPILER_LAUNCHER= \
    && cmake --build --preset default --target placegraphd placegraph placegraph-sim

FROM debian:12
RUN apt-get update && apt-get install -y --no-install-recommends libfastrtps2.9 libsqlite3-0 \
      libopencv-imgcodecs406 libopencv-imgproc406 libopencv-core406 \
    && rm -rf /var/lib/apt/lists/*
COPY --from=build /src/build/default/service/daemon/placegraphd /usr/local/bin/
COPY --from=build /src/build/default/client/cli/placegraph /usr/local/bin/
COPY --from=build /src/build/default/client/sim/placegraph-sim /usr/local/bin/
COPY deploy/placegraphd.conf /etc/placegraph/placegraphd.conf
VOLUME /var/lib/placegraph
ENTRYPOINT ["/usr/local/bin/placegraphd", "--config", "/etc/placegraph/placegraphd.conf"]
