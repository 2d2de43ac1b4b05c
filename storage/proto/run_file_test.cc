#include "storage/proto/run_file.h"

#include <gtest/gtest.h>

namespace placegraph::storage {
namespace {

TEST(RunFile, Placeholder) { EXPECT_TRUE(true); }

}  // namespace
}  // namespace placegraph::storage
