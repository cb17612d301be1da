#pragma once
// Sizes of heavy property tests under ASan + UBSan (VARM_SANITIZE, scripts/go
// asan), where the code runs 10-50 times slower: a prefix of the same seeded
// trials, or a smaller instance of the same case, reaches the same memory and
// UB paths. Release runs the full size.

namespace varm::test {

/// True in the sanitizer build.
inline constexpr bool kSanitized =
#ifdef VARM_SANITIZE
    true;
#else
    false;
#endif

/// `release` in Release, `sanitized` under ASan + UBSan.
constexpr int sized(int release, int sanitized) { return kSanitized ? sanitized : release; }

}  // namespace varm::test
