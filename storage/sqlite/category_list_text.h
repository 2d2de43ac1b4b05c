// How map_categories stores a map's category list and prior: comma-separated text (a name holds
// no comma: mapping::CheckMapCategories), so `sqlite3 -readonly map.db` shows them as they are.
#ifndef PLACEGRAPH_STORAGE_SQLITE_CATEGORY_LIST_TEXT_H_
#define PLACEGRAPH_STORAGE_SQLITE_CATEGORY_LIST_TEXT_H_

#include <string>
#include <string_view>
#include <vector>

#include "service/core/status.h"

namespace placegraph::storage::sqlite {

std::string JoinCategoryNames(const std::vector<std::string>& names);
std::vector<std::string> SplitCategoryNames(std::string_view text);
// Each value with 17 significant digits, so it reads back exactly; "" for an empty prior.
std::string JoinCategoryPrior(const std::vector<double>& prior);
// kInternal naming the entry when one is not a number.
Result<std::vector<double>> SplitCategoryPrior(std::string_view text);

}  // namespace placegraph::storage::sqlite

#endif  // PLACEGRAPH_STORAGE_SQLITE_CATEGORY_LIST_TEXT_H_
