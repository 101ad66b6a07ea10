#pragma once
// Whether the tests run under AddressSanitizer (scripts/test-sanitized). Its quarantine keeps
// freed memory resident, so a test that measures the resident size cannot tell a leak from it:
// such tests skip themselves there (LeakSanitizer looks for leaks instead).
namespace slamnav::testing {

#if defined(__SANITIZE_ADDRESS__)
inline constexpr bool kUnderAddressSanitizer = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
inline constexpr bool kUnderAddressSanitizer = true;
#else
inline constexpr bool kUnderAddressSanitizer = false;
#endif
#else
inline constexpr bool kUnderAddressSanitizer = false;
#endif

}  // namespace slamnav::testing
