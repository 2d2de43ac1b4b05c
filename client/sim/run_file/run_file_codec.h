// Conversions between the simulator's run types and the generated run_file.proto messages.
// Internal to placegraph_run_file: only run_file.cc and the codec's own files include it.
#ifndef PLACEGRAPH_CLIENT_SIM_RUN_FILE_RUN_FILE_CODEC_H_
#define PLACEGRAPH_CLIENT_SIM_RUN_FILE_RUN_FILE_CODEC_H_

#include "client/sim/simulation_run.h"
#include "service/core/status.h"
#include "client/sim/run_file/run_file.pb.h"

namespace placegraph::sim::run_file {

// Messages a robot publishes (run_file_messages.cc).
void ToProto(const core::Pose& in, proto::Pose* out);
core::Pose FromProto(const proto::Pose& in);
void ToProto(const sim::SimulationEvent& in, proto::Event* out);
// INVALID_ARGUMENT for an event with no message, an unknown tracking state, a class id
// beyond 16 bits, descriptors that do not match the landmark count, or a scan whose
// ranges and qualities differ in length.
Result<sim::SimulationEvent> FromProto(const proto::Event& in);

// Ground truth (run_file_truth.cc).
void ToProto(const sim::KeyframeTruth& in, proto::KeyframeTruth* out);
Result<sim::KeyframeTruth> FromProto(const proto::KeyframeTruth& in);
void ToProto(const sim::GroundTruth& in, proto::GroundTruth* out);
// INVALID_ARGUMENT for an unknown enum value or a raster whose runs do not fill it.
Result<sim::GroundTruth> FromProto(const proto::GroundTruth& in);

}  // namespace placegraph::sim::run_file

#endif  // PLACEGRAPH_CLIENT_SIM_RUN_FILE_RUN_FILE_CODEC_H_
