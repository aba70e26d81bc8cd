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

/// Marks a declaration that is to go (spec 12.5): it keeps working for the rest of the major
/// version; the message names its replacement. Define VAC_NO_DEPRECATED to hide such
/// declarations (`#ifndef VAC_NO_DEPRECATED` around them) and check a program is ready for
/// the next major version.
#define VAC_DEPRECATED(message) [[deprecated(message)]]
