// One table of an enum's names, read both ways: a value's name for output, a name's value for
// input. Each enum's table lists every value once, in declaration order (coversInOrder, in a
// static_assert beside the table).
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace graspsim::common {

template <class E, std::size_t N>
using EnumNames = std::array<std::pair<E, const char*>, N>;

// The name of `value`; "unknown" for a value the table lacks.
template <class E, std::size_t N>
constexpr const char* nameOf(const EnumNames<E, N>& names, E value) {
  for (const auto& [v, name] : names) {
    if (v == value) return name;
  }
  return "unknown";
}

// The value named `name`, or nullopt.
template <class E, std::size_t N>
constexpr std::optional<E> valueOf(const EnumNames<E, N>& names, std::string_view name) {
  for (const auto& [v, n] : names) {
    if (name == n) return v;
  }
  return std::nullopt;
}

// "a, b, c": the names in table order, for a message listing what is allowed.
template <class E, std::size_t N>
std::string namesOf(const EnumNames<E, N>& names) {
  std::string out;
  for (const auto& [v, n] : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

// Whether the table lists each of the enum's values 0 .. N-1 once, in order.
template <class E, std::size_t N>
constexpr bool coversInOrder(const EnumNames<E, N>& names) {
  for (std::size_t i = 0; i < N; ++i) {
    if (static_cast<std::size_t>(names[i].first) != i) return false;
  }
  return true;
}

}  // namespace graspsim::common
