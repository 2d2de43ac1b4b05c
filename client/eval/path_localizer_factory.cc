#include "client/eval/path_localizer_factory.h"

#include <memory>

#include "service/mapping/localization/path_localizer.h"
#include "service/mapping/localization/path_localizer_options.h"

namespace placegraph::eval {

LocalizerFactory PathLocalizerFactory() {
  return [](const LocalizationLayer& layer) -> Result<Localizer> {
    std::shared_ptr<const mapping::localization::LocalizationMap> map =
        mapping::localization::BuildLocalizationMap(layer.junctions, layer.edges, layer.objects);
    auto options = std::make_shared<const mapping::localization::PathLocalizerOptions>();
    return Localizer([map, options](const core::LocalizeRequest& request) {
      return mapping::localization::LocalizePath(*map, request, *options);
    });
  };
}

}  // namespace placegraph::eval
