// The flags `placegraph map create` takes for a map's place categories: --categories a,b,c and
// --category-prior a=0.3,b=0.2 (categories it leaves out share what is left equally).
#ifndef PLACEGRAPH_CLIENT_CLI_CATEGORY_LIST_FLAGS_H_
#define PLACEGRAPH_CLIENT_CLI_CATEGORY_LIST_FLAGS_H_

#include <string>

#include "service/core/map_categories.h"
#include "service/core/status.h"

namespace placegraph::cli {

// `names`: comma-separated ("" : the default list); `prior`: NAME=P pairs, comma-separated ("":
// uniform). INVALID_ARGUMENT names the broken rule: an empty name, a prior naming no category of
// the list, a P that is no number or not > 0, priors summing to 1 or more with categories left
// over, or a list mapping::CheckMapCategories refuses.
Result<core::MapCategories> ParseCategoryFlags(const std::string& names, const std::string& prior);

}  // namespace placegraph::cli

#endif  // PLACEGRAPH_CLIENT_CLI_CATEGORY_LIST_FLAGS_H_
