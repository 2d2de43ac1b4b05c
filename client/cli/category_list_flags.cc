#include "client/cli/category_list_flags.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <sstream>
#include <vector>

#include "service/mapping/place_category_filter.h"

namespace placegraph::cli {
namespace {

std::vector<std::string> Split(const std::string& text) {
  std::vector<std::string> fields;
  std::stringstream in(text);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  if (!text.empty() && text.back() == ',') fields.emplace_back();
  return fields;
}

}  // namespace

Result<core::MapCategories> ParseCategoryFlags(const std::string& names, const std::string& prior) {
  core::MapCategories categories;
  if (!names.empty()) categories.names = Split(names);
  const std::vector<std::string> list = mapping::CategoryNamesOf(categories);
  if (!prior.empty()) {
    std::map<std::string, double> given;
    for (const std::string& pair : Split(prior)) {
      const size_t eq = pair.find('=');
      if (eq == std::string::npos) return InvalidArgument("--category-prior wants NAME=P pairs, got '" + pair + "'");
      const std::string name = pair.substr(0, eq), value = pair.substr(eq + 1);
      if (std::find(list.begin(), list.end(), name) == list.end()) {
        return InvalidArgument("--category-prior names '" + name + "', which is not one of the map's categories");
      }
      char* end = nullptr;
      const double p = std::strtod(value.c_str(), &end);
      if (value.empty() || *end != '\0' || !std::isfinite(p) || !(p > 0.0)) {
        return InvalidArgument("--category-prior " + name + "=" + value + ": the prior must be a number > 0");
      }
      given[name] = p;
    }
    double sum = 0.0;
    for (const auto& [name, p] : given) sum += p;
    const size_t left = list.size() - given.size();
    if (left > 0 && sum >= 1.0) {
      return InvalidArgument("--category-prior sums to " + std::to_string(sum) + ", leaving nothing for the " +
                             std::to_string(left) + " categories it does not name");
    }
    for (const std::string& name : list) {
      auto it = given.find(name);
      categories.prior.push_back(it != given.end() ? it->second : (1.0 - sum) / static_cast<double>(left));
    }
  }
  if (Status s = mapping::CheckMapCategories(categories); !s.ok()) return InvalidArgument("--categories: " + s.message());
  return categories;
}

}  // namespace placegraph::cli
