// What placegraph-bench-faults prints for each scenario: the counts, the rates and restart times
// as ratios against the same vendor's no-fault baseline of the same run, the daemon's RSS over
// time; and each scenario as one JSON object for the closing line.
#ifndef PLACEGRAPH_BENCH_FAULTS_FAULT_REPORT_H_
#define PLACEGRAPH_BENCH_FAULTS_FAULT_REPORT_H_

#include <string>

#include "bench/faults/scenario.h"

namespace placegraph::bench {

// `baseline` is the vendor's no-fault scenario of this run, or nullptr when none was run.
std::string FormatScenario(const ScenarioResult& result, const ScenarioResult* baseline);
std::string ScenarioJson(const ScenarioResult& result, const ScenarioResult* baseline);

}  // namespace placegraph::bench

#endif  // PLACEGRAPH_BENCH_FAULTS_FAULT_REPORT_H_
