// The junction classes' names as the paper's confusion matrix and our tools print them
// (NONE, END, T, L, CROSS), and back. Training, evaluation and the scans command use them.
#ifndef PLACEGRAPH_CLIENT_TRAIN_JUNCTION_CLASS_NAMES_H_
#define PLACEGRAPH_CLIENT_TRAIN_JUNCTION_CLASS_NAMES_H_

#include <array>
#include <optional>
#include <string_view>

#include "service/core/queries.h"

namespace placegraph::train {

inline constexpr int kJunctionClasses = 5;  // JunctionType values 0..4

// Every class in JunctionType order.
inline constexpr std::array<core::JunctionType, kJunctionClasses> kAllJunctionClasses = {
    core::JunctionType::kNone, core::JunctionType::kEnd, core::JunctionType::kT, core::JunctionType::kL,
    core::JunctionType::kCross};

std::string_view JunctionClassName(core::JunctionType type);

// The class named `name` (upper or lower case), or nullopt.
std::optional<core::JunctionType> ParseJunctionClass(std::string_view name);

}  // namespace placegraph::train

#endif  // PLACEGRAPH_CLIENT_TRAIN_JUNCTION_CLASS_NAMES_H_
