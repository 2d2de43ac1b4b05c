// placegraph-bench-junctions: the per-scan cost of the junction classifier as the daemon runs it
// (the shipped model through CreateJunctionClassifier: signature + SVM on a core::Scan), per
// scanner model, as a ratio against OpenCV's raw SVM predict on a ready feature vector timed in
// the same run, next to the scan budget of 3 robots at 10 Hz. Ends with one JSON line.
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include "bench/common/median.h"
#include "client/sim/junction_scan_set.h"
#include "service/mapping/junctions/junction_classifier_factory.h"
#include "service/mapping/junctions/scan_signature.h"

namespace placegraph::bench {
namespace {

constexpr int kRobots = 3;
constexpr double kScanRateHz = 10.0;

double ThreadSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Figures {
  std::string scanner;
  double classify_us = 0;  // signature + SVM, per scan
  double raw_us = 0;       // cv::ml::SVM::predict on the ready signature, per scan
};

int Run(int rounds, const std::filesystem::path& model_path) {
  mapping::junctions::JunctionClassifierOptions options;
  options.model_path = model_path.string();
  auto classifier = mapping::junctions::CreateJunctionClassifier(options);
  if (!classifier.ok()) {
    std::cerr << "placegraph-bench-junctions: " << classifier.status().ToString() << "\n";
    return 1;
  }
  // The floor: the same model's SVM, read straight with OpenCV.
  cv::FileStorage fs(model_path.string(), cv::FileStorage::READ);
  cv::Ptr<cv::ml::SVM> raw = cv::ml::SVM::create();
  raw->read(fs["opencv_ml_svm"]);
  mapping::junctions::ScanSignatureOptions signature;  // the shipped model's (defaults)

  std::vector<Figures> figures;
  for (const sim::ScannerModel& model : sim::StandardScannerModels()) {
    sim::JunctionScanSetOptions set;
    set.buildings = 2;
    set.scans_per_class = 40;
    set.scanners = {model};
    auto scans = sim::GenerateJunctionScanSet(set);
    if (!scans.ok()) {
      std::cerr << "placegraph-bench-junctions: " << scans.status().ToString() << "\n";
      return 1;
    }
    std::vector<cv::Mat> rows;
    for (const sim::LabelledScan& s : *scans) {
      auto d = mapping::junctions::ScanSignature(s.scan, signature);
      if (d.ok()) rows.push_back(cv::Mat(1, signature.num_bins, CV_32F, d->data()).clone());
    }
    std::vector<double> classify, floor;
    int sink = 0;
    for (int r = 0; r < rounds; ++r) {
      // Alternate the two so load from other processes hits both alike.
      double t0 = ThreadSeconds();
      for (const sim::LabelledScan& s : *scans) {
        auto type = (*classifier)->Classify(s.scan);
        sink += type.ok() ? static_cast<int>(*type) : 0;
      }
      classify.push_back((ThreadSeconds() - t0) / static_cast<double>(scans->size()) * 1e6);
      t0 = ThreadSeconds();
      for (const cv::Mat& row : rows) sink += static_cast<int>(raw->predict(row));
      floor.push_back((ThreadSeconds() - t0) / static_cast<double>(rows.size()) * 1e6);
    }
    if (sink == -1) std::cerr << "";  // keep the work
    figures.push_back({model.name, Median(classify), Median(floor)});
  }

  const double budget_us = 1e6 / (kRobots * kScanRateHz);
  std::printf("junction classifier per scan (median of %d rounds, thread CPU time), shipped model:\n", rounds);
  std::printf("  %-10s %8s %8s %7s  %s\n", "scanner", "us/scan", "raw us", "ratio", "share of one core at 3 robots x 10 Hz");
  for (const Figures& f : figures) {
    std::printf("  %-10s %8.1f %8.1f %7.2f  %.4f%% (budget %.0f us a scan)\n", f.scanner.c_str(), f.classify_us,
                f.raw_us, f.classify_us / f.raw_us, 100.0 * f.classify_us / budget_us, budget_us);
  }
  std::printf("{\"rounds\": %d, \"robots\": %d, \"scan_rate_hz\": %.0f, \"budget_us_per_scan\": %.1f, \"scanners\": [",
              rounds, kRobots, kScanRateHz, budget_us);
  for (size_t i = 0; i < figures.size(); ++i) {
    const Figures& f = figures[i];
    std::printf("%s{\"scanner\": \"%s\", \"us_per_scan\": %.2f, \"raw_svm_us\": %.2f, \"ratio\": %.3f, "
                "\"core_share_at_budget\": %.6f}",
                i ? ", " : "", f.scanner.c_str(), f.classify_us, f.raw_us, f.classify_us / f.raw_us,
                f.classify_us / budget_us);
  }
  std::printf("]}\n");
  return 0;
}

}  // namespace
}  // namespace placegraph::bench

int main(int argc, char** argv) {
  int rounds = 9;
  std::filesystem::path model = std::filesystem::path(PLACEGRAPH_BENCH_SOURCE_DIR) / "data" / "junction_model.yml.gz";
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--rounds") {
      rounds = std::max(1, std::atoi(argv[i + 1]));
    } else if (flag == "--model") {
      model = argv[i + 1];
    } else {
      std::cerr << "usage: placegraph-bench-junctions [--rounds N] [--model FILE]\n";
      return 2;
    }
  }
  return placegraph::bench::Run(rounds, model);
}
