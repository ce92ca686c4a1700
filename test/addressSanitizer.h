// SPDX-License-Identifier: GPL-3.0-or-later
// SOVS_ADDRESS_SANITIZER is defined when the file is compiled under AddressSanitizer: GCC says so by
// __SANITIZE_ADDRESS__, clang 14 only through __has_feature(address_sanitizer).
#ifndef sovsAddressSanitizer_h
#define sovsAddressSanitizer_h

#if defined(__SANITIZE_ADDRESS__)
#define SOVS_ADDRESS_SANITIZER
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define SOVS_ADDRESS_SANITIZER
#endif
#endif

#endif
