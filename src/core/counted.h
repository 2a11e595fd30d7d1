// A count with its noun in the right number — "1 triangle", "2 triangles", "0 particles" — for
// every status line and panel text that prints how many of something there are.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace cglab {

// "N NOUN" with the singular for exactly one, else the plural (by default the singular and "s").
std::string counted(long long n, std::string_view singular, std::string_view plural = {});
inline std::string counted(std::size_t n, std::string_view singular, std::string_view plural = {}) {
  return counted(static_cast<long long>(n), singular, plural);
}
inline std::string counted(int n, std::string_view singular, std::string_view plural = {}) {
  return counted(static_cast<long long>(n), singular, plural);
}
inline std::string counted(unsigned n, std::string_view singular, std::string_view plural = {}) {
  return counted(static_cast<long long>(n), singular, plural);
}

}  // namespace cglab
