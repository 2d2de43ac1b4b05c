# Deployment tests (label deploy): the image and a fleet in podman containers, three "hosts" in
# network namespaces with link faults, the systemd unit. Python 3 scripts, each given the build
# folder; exit 77 is a skip (no podman, no root, no systemd-analyze), which ctest reports as such.
# Each makes its own confinement: the container test a pod whose network holds only loopback, the
# multi-host test namespaces joined only to each other (it overrides the loopback profiles the
# suite's environment names with profiles for its private network).
find_package(Python3 REQUIRED COMPONENTS Interpreter)

function(placegraph_add_deploy_test name timeout)
  add_test(NAME ${name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py ${PROJECT_BINARY_DIR})
  set_tests_properties(${name} PROPERTIES LABELS "deploy;${ARGN}" TIMEOUT ${timeout} SKIP_RETURN_CODE 77)
endfunction()

# Measured: 70 s (image 20 s, fleet of 3 robots with a daemon restart 45 s).
placegraph_add_deploy_test(container_fleet_test 300 containers dds)
# Measured: 115 s (30 s cut, two 20 s loss phases, robots at 6 Hz).
placegraph_add_deploy_test(multi_host_test 300 dds)
placegraph_add_deploy_test(systemd_unit_test 60 unit)
# The Containerfile's runtime packages against what ldd lists for this build (3 s).
placegraph_add_deploy_test(runtime_packages_test 60 unit)
