// What changes when geofig is built with AddressSanitizer (the asan preset,
// the fuzz build), for the one place that must know.
#pragma once

#if defined(__SANITIZE_ADDRESS__)
#define GEOFIG_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GEOFIG_ADDRESS_SANITIZER 1
#endif
#endif

namespace geofig::base {

// Whether AddressSanitizer is on: it reserves terabytes of address space, so
// no RLIMIT_AS can be set under it.
#ifdef GEOFIG_ADDRESS_SANITIZER
inline constexpr bool kAddressSanitizer = true;
#else
inline constexpr bool kAddressSanitizer = false;
#endif

}  // namespace geofig::base
