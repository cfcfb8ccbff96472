#pragma once
// RIGSCOPE_ADDRESS_SANITIZER is 1 when this translation unit is built with AddressSanitizer (GCC
// or clang), else 0: for the few places where a sanitized process behaves differently on purpose.

#if defined(__SANITIZE_ADDRESS__)
#define RIGSCOPE_ADDRESS_SANITIZER 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define RIGSCOPE_ADDRESS_SANITIZER 1
#endif
#endif
#ifndef RIGSCOPE_ADDRESS_SANITIZER
#define RIGSCOPE_ADDRESS_SANITIZER 0
#endif
