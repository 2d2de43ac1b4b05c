// What a fuzz target asserts beyond "no crash": a property the product promises. A broken one
// prints the property and aborts, so libFuzzer keeps the input as a crash.
#ifndef PLACEGRAPH_TESTS_FUZZ_FUZZ_EXPECT_H_
#define PLACEGRAPH_TESTS_FUZZ_FUZZ_EXPECT_H_

#include <cstdio>
#include <cstdlib>

namespace placegraph::fuzz {

inline void Expect(bool holds, const char* property) {
  if (holds) return;
  std::fprintf(stderr, "fuzz: property broken: %s\n", property);
  std::abort();
}

}  // namespace placegraph::fuzz

#endif  // PLACEGRAPH_TESTS_FUZZ_FUZZ_EXPECT_H_
