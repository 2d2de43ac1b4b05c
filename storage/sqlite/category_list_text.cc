#include "storage/sqlite/category_list_text.h"

#include <charconv>
#include <cstdio>

namespace placegraph::storage::sqlite {
namespace {

std::vector<std::string_view> Fields(std::string_view text) {
  std::vector<std::string_view> fields;
  if (text.empty()) return fields;
  for (size_t start = 0;;) {
    const size_t comma = text.find(',', start);
    fields.push_back(text.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

}  // namespace

std::string JoinCategoryNames(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ",") + name;
  return text;
}

std::vector<std::string> SplitCategoryNames(std::string_view text) {
  std::vector<std::string> names;
  for (std::string_view field : Fields(text)) names.emplace_back(field);
  return names;
}

std::string JoinCategoryPrior(const std::vector<double>& prior) {
  std::string text;
  for (const double p : prior) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.17g", p);
    text += (text.empty() ? "" : ",") + std::string(buffer);
  }
  return text;
}

Result<std::vector<double>> SplitCategoryPrior(std::string_view text) {
  std::vector<double> prior;
  for (std::string_view field : Fields(text)) {
    double value = 0;
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), value);
    if (error != std::errc() || end != field.data() + field.size()) {
      return Internal("map_categories.prior holds '" + std::string(field) + "', not a number");
    }
    prior.push_back(value);
  }
  return prior;
}

}  // namespace placegraph::storage::sqlite
