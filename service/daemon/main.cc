// placegraphd: parses its options, starts the daemon, waits for SIGINT/SIGTERM, shuts down.
#include <csignal>
#include <cstdio>
#include <string>
#include <vector>

#include "service/core/log.h"
#include "service/daemon/daemon.h"
#include "service/daemon/daemon_options.h"
#include "service/daemon/junction_model.h"
#include "service/mapping/place_segmenter_factory.h"
#include "service/options/option_table.h"

int main(int argc, char** argv) {
  using namespace placegraph;
  const std::vector<std::string> args(argv + 1, argv + argc);
  auto options = daemon::ParseDaemonArguments(args);
  if (!options.ok()) {
    std::fprintf(stderr, "placegraphd: %s\n\n%s", options.status().message().c_str(),
                 daemon::DaemonUsage().c_str());
    return 2;
  }
  if (options->help) {
    std::fputs(daemon::DaemonUsage().c_str(), stdout);
    return 0;
  }
  if (options->print_config) {
    std::fputs(options::FormatConfig(daemon::DescribeDaemonOptions(*options)).c_str(), stdout);
    return 0;
  }
  SetLogLevel(options->log_level);

  // Signals are taken synchronously by this thread; the DDS threads never see them.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  daemon::Daemon::SegmenterFactory make_segmenter;
  daemon::Daemon::Classifier classifier;
  if (options->mapping) {
    make_segmenter = [segmenter = options->segmenter] { return mapping::CreatePlaceSegmenter(segmenter); };
    auto loaded = daemon::LoadJunctionModel(options->junction_model);
    if (!loaded.ok()) {
      PG_LOG(kError) << "cannot start: " << loaded.status().ToString();
      return 1;
    }
    classifier = std::move(loaded).value();
  }
  auto started = daemon::Daemon::Start(*options, std::move(make_segmenter), std::move(classifier));
  if (!started.ok()) {
    PG_LOG(kError) << "cannot start: " << started.status().ToString();
    return 1;
  }
  int signal_number = 0;
  sigwait(&signals, &signal_number);
  PG_LOG(kInfo) << "signal " << signal_number << ": stopping intake, draining";
  const Status s = started.value()->Shutdown();
  return s.ok() ? 0 : 1;
}
