// SLICECAST_ASAN: defined when the test is built with AddressSanitizer (GCC or Clang), whose
// shadow memory and quarantine change what address-space limits and resident memory mean.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define SLICECAST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SLICECAST_ASAN 1
#endif
#endif
