#include "service/mapping/place_segmenter_options.h"

namespace placegraph::mapping {
namespace {

constexpr options::EnumNames<SegmenterAlgorithm, 1> kAlgorithms = {{{SegmenterAlgorithm::kSt360, "st360"}}};

}  // namespace

Status PlaceSegmenterOptions::Validate() const {
  switch (algorithm) {
    case SegmenterAlgorithm::kSt360:
      if (Status s = st360::WithAblation(st360, ablation).Validate(); !s.ok()) {
        return InvalidArgument("st360." + s.message());
      }
      return Status::Ok();
  }
  return InvalidArgument("algorithm is unknown");
}

const options::OptionTable<PlaceSegmenterOptions>& PlaceSegmenterOptionTable() {
  using O = PlaceSegmenterOptions;
  static const options::OptionTable<O> table = [] {
    options::OptionTable<O> t = {
        options::ChoiceField("algorithm", &O::algorithm, options::EnumChoices(kAlgorithms),
                             [](std::string_view name) { return options::ParseEnum(kAlgorithms, name); },
                             "the place segmenter: st360 (360ST-Mapping), the only one so far"),
    };
    options::AddPart(t, "st360", &O::st360, st360::St360OptionTable());
    return t;
  }();
  return table;
}

}  // namespace placegraph::mapping
