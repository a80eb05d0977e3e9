#pragma once
/// \file muscle.hpp
/// The five intrinsic laryngeal muscles the model activates, by name rather than by index, and a
/// value per muscle.
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace vfbeam {

/// The muscles in model order (the Tissue enum's first five, docs/posture.md §2).
enum class Muscle { lca, ia, pca, ct, ta };

inline constexpr std::array<Muscle, 5> kMuscles{Muscle::lca, Muscle::ia, Muscle::pca, Muscle::ct, Muscle::ta};

/// The muscle's place in model order, 0 (lca) … 4 (ta).
constexpr std::size_t index_of(Muscle m) { return static_cast<std::size_t>(m); }

/// "lca", "ia", "pca", "ct", "ta": the names of the JSON keys and CSV columns (a_lca …).
constexpr const char* to_string(Muscle m) {
  constexpr std::array<const char*, 5> names{"lca", "ia", "pca", "ct", "ta"};
  return names[index_of(m)];
}

/// The muscle a name denotes, in any letter case, with or without the `a_` of the CSV columns
/// ("lca", "LCA", "a_lca"); nullopt for anything else.
std::optional<Muscle> muscle_named(std::string_view name);

/// A value per muscle, indexed by Muscle.
template <class T>
struct PerMuscle {
  std::array<T, 5> values{};
  constexpr T& operator[](Muscle m) { return values[index_of(m)]; }
  constexpr const T& operator[](Muscle m) const { return values[index_of(m)]; }
  friend constexpr bool operator==(const PerMuscle&, const PerMuscle&) = default;
};

}  // namespace vfbeam
