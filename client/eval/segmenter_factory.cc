#include "client/eval/segmenter_factory.h"

#include <array>
#include <string>

namespace placegraph::eval {
namespace {

constexpr std::array<std::string_view, 4> kNames = {"none", "objects", "covisibility", "merge"};

}  // namespace

std::string_view AblationName(Ablation ablation) { return kNames[static_cast<size_t>(ablation)]; }

std::optional<Ablation> ParseAblation(std::string_view name) {
  for (size_t i = 0; i < kNames.size(); ++i) {
    if (kNames[i] == name) return static_cast<Ablation>(i);
  }
  return std::nullopt;
}

std::vector<std::string> AblationNames() { return {kNames.begin(), kNames.end()}; }

}  // namespace placegraph::eval
