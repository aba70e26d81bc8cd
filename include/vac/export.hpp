// SPDX-License-Identifier: MIT
// Which declarations a shared libvac exports. Every public header wraps its declarations in
// VAC_API_BEGIN / VAC_API_END; the libraries are compiled with hidden visibility, so only
// what these headers declare is visible to programs that link libvac, and internals
// (declared in src/ only), pugixml, Protobuf and the standard library stay private.
// In a static build the markers change nothing.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define VAC_API_BEGIN _Pragma("GCC visibility push(default)")
#define VAC_API_END _Pragma("GCC visibility pop")
/// Marks one declaration outside a VAC_API_BEGIN / VAC_API_END block as exported.
#define VAC_API __attribute__((visibility("default")))
#else
#define VAC_API_BEGIN
#define VAC_API_END
#define VAC_API
#endif
