// The JSON reader tests check the CLI's --json output with (client/json/json_value.h), under the
// name the tests have always used.
#ifndef PLACEGRAPH_TESTS_TESTING_JSON_VALUE_H_
#define PLACEGRAPH_TESTS_TESTING_JSON_VALUE_H_

#include "client/json/json_value.h"

namespace placegraph::testing {
using json::JsonValue;
}  // namespace placegraph::testing

#endif  // PLACEGRAPH_TESTS_TESTING_JSON_VALUE_H_
