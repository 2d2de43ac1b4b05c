#include "service/daemon/localize_options.h"

#include <string>
#include <string_view>

namespace placegraph::daemon {

const options::OptionTable<mapping::localization::PathLocalizerOptions>& LocalizeOptionTable() {
  using O = mapping::localization::PathLocalizerOptions;
  static const options::OptionTable<O> table = {
      options::Field("gamma1", &O::gamma1, "γ1, Eq. 1 and 3: weight of the objects' distance differences d_o (1/m)"),
      options::Field("gamma2", &O::gamma2, "γ2, Eq. 1 and 3: weight of the node-distance differences d_α (1/m)"),
      options::Field("f_i", &O::f_i, "f_i, Eq. 5: factor per object without correspondence, in (0, 1]"),
      options::Field("turn_gate_rad", &O::turn_gate_rad,
                     "§3.3: consecutive edges fit only if the map's turn is this near the measured one (rad; 10°)"),
      options::Field("length_gate_m", &O::length_gate_m,
                     "a segment fits an edge when |d_α| <= this + length_gate_fraction * the edge's length (m)"),
      options::Field("length_gate_fraction", &O::length_gate_fraction, "... plus this share of the edge's length"),
      options::Field("object_gate_m", &O::object_gate_m, "a map and a seen object farther apart along the edge never pair (m)"),
      options::Field("view_ahead_m", &O::view_ahead_m,
                     "on the edge the robot is inside, objects up to this far ahead of it count as expected (m)"),
      options::Field("default_top_k", &O::default_top_k, "paths a reply lists when the request asks for 0"),
      options::Field("max_top_k", &O::max_top_k, "the most paths a request may ask for (a reply holds 32)"),
      options::Field("max_steps", &O::max_steps, "travelled segments a request may hold (P - 1)"),
  };
  return table;
}

Status ValidateLocalizeOptions(const mapping::localization::PathLocalizerOptions& options) {
  Status status = options.Validate();
  if (status.ok()) return status;
  std::string message = status.message();
  constexpr std::string_view kPart = "localizer options: ";
  if (message.starts_with(kPart)) message.erase(0, kPart.size());
  return InvalidArgument(message);
}

}  // namespace placegraph::daemon
