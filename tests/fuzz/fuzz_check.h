#pragma once
// FUZZ_CHECK(cond, what): a property every input must keep. On violation it prints what and
// aborts, which libFuzzer reports as a crash and saves the input (crash-*).
#include <cstdio>
#include <cstdlib>

#define FUZZ_CHECK(cond, what)                                                     \
  do {                                                                             \
    if (!(cond)) {                                                                 \
      std::fprintf(stderr, "FUZZ_CHECK failed at %s:%d: %s\n", __FILE__, __LINE__, \
                   static_cast<const char*>(what));                                \
      std::abort();                                                                \
    }                                                                              \
  } while (0)
