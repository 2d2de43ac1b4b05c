#include "service/mapping/localization/path_localizer_options.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace placegraph::mapping::localization {

PathLocalizerOptions PathLocalizerOptions::Paper() {
  PathLocalizerOptions o;
  o.length_gate_m = std::numeric_limits<double>::infinity();
  o.length_gate_fraction = 0;
  o.object_gate_m = std::numeric_limits<double>::infinity();
  return o;
}

Status PathLocalizerOptions::Validate() const {
  auto bad = [](const char* rule) { return InvalidArgument(std::string("localizer options: ") + rule); };
  auto finite_at_least = [](double v, double lo) { return std::isfinite(v) && v >= lo; };
  auto at_least = [](double v, double lo) { return !std::isnan(v) && v >= lo; };
  if (!finite_at_least(gamma1, 0)) return bad("gamma1 must be finite and >= 0");
  if (!finite_at_least(gamma2, 0)) return bad("gamma2 must be finite and >= 0");
  if (!(f_i > 0 && f_i <= 1)) return bad("f_i must be in (0, 1]");
  if (!(turn_gate_rad > 0 && turn_gate_rad <= std::numbers::pi)) return bad("turn_gate_rad must be in (0, pi]");
  if (!at_least(length_gate_m, 0)) return bad("length_gate_m must be >= 0");
  if (!at_least(length_gate_fraction, 0)) return bad("length_gate_fraction must be >= 0");
  if (!(object_gate_m > 0) || std::isnan(object_gate_m)) return bad("object_gate_m must be > 0");
  if (!finite_at_least(view_ahead_m, 0)) return bad("view_ahead_m must be finite and >= 0");
  if (default_top_k < 1 || default_top_k > max_top_k) return bad("1 <= default_top_k <= max_top_k");
  if (max_steps < 1) return bad("max_steps must be >= 1");
  return Status::Ok();
}

}  // namespace placegraph::mapping::localization
