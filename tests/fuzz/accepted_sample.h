// The README's validation rules restated on their own, for the fuzz targets: whatever
// service/ingest/validation accepts must obey them, whatever it refuses must break one.
#ifndef PLACEGRAPH_TESTS_FUZZ_ACCEPTED_SAMPLE_H_
#define PLACEGRAPH_TESTS_FUZZ_ACCEPTED_SAMPLE_H_

#include <cstddef>

#include "service/core/edge_state.h"
#include "service/core/ingest_messages.h"
#include "service/transport/message_dispatch.h"

namespace placegraph::fuzz {

// Each true when the sample obeys every stateless rule README lists for its type (default
// options: 64-byte ids, COCO's 80 classes, 4,096 beams, ...).
bool ObeysRules(const core::Keyframe& keyframe);
bool ObeysRules(const core::DetectionSet& detections);
bool ObeysRules(const core::Scan& scan);
bool ObeysRules(const core::LoopClosure& loop_closure);
bool ObeysRules(const core::EdgeStateReport& report);
// `categories`: the length of the vector's map's category list.
bool ObeysRules(const core::CategoryVector& vector, size_t categories);

// What the daemon does with a received ingest sample, checked: the wire enums (CheckWireEnums),
// then the ingest validation, whose verdict must be ObeysRules'. A category vector is checked
// against the default list's length and its own. Other types are ignored.
void CheckReceivedSample(const transport::WireMessage& message);

}  // namespace placegraph::fuzz

#endif  // PLACEGRAPH_TESTS_FUZZ_ACCEPTED_SAMPLE_H_
