#pragma once
// Whether the tests were built with AddressSanitizer or ThreadSanitizer (scripts/harden.sh).
// fork(2) copies the sanitizer's large shadow-memory mappings, so a fork costs about 15 times as
// much there; tests made of hundreds of forks sample fewer cases in such a build (and say so).
#if defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer)
#define ROUGHSPHERE_SANITIZED_BUILD 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define ROUGHSPHERE_SANITIZED_BUILD 1
#endif

namespace roughsphere::test {
#ifdef ROUGHSPHERE_SANITIZED_BUILD
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif
}  // namespace roughsphere::test
