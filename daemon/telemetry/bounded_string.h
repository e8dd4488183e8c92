#pragma once
// Fixed-size, NUL-terminated text fields of DDS messages (IDL string<N-1> <-> char[N]).
#include <cstddef>
#include <cstring>
#include <string_view>

namespace strider::dds {

/// Copies `text` into `dst`, truncated to N-1 characters and NUL-terminated.
/// Returns false if `text` was truncated. Real-time safe.
template <std::size_t N>
bool copy_bounded(char (&dst)[N], std::string_view text) noexcept {
  static_assert(N >= 1);
  const std::size_t n = text.size() < N - 1 ? text.size() : N - 1;
  std::memcpy(dst, text.data(), n);
  dst[n] = '\0';
  return n == text.size();
}

/// The text of a fixed field: up to the first NUL, at most N-1 characters (what goes on the
/// wire; an unterminated field loses its last character). Real-time safe.
template <std::size_t N>
std::string_view bounded_view(const char (&src)[N]) noexcept {
  static_assert(N >= 1);
  std::size_t n = 0;
  while (n < N - 1 && src[n] != '\0') ++n;
  return {src, n};
}

}  // namespace strider::dds
