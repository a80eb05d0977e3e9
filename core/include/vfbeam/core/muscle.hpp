#pragma once
/// \file muscle.hpp
/// The five intrinsic laryngeal muscles the model activates, by name rather than by index, and a
/// value per muscle.
#include <array>
#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

namespace vfbeam {

/// The muscles in model order (the Tissue enum's first five, docs/posture.md §2).
enum class Muscle { lca, ia, pca, ct, ta };

inline constexpr std::array<Muscle, 5> kMuscles{Muscle::lca, Muscle::ia, Muscle::pca, Muscle::ct, Muscle::ta};

/// The muscle's place in model order, 0 (lca) … 4 (ta).
constexpr std::size_t index_of(Muscle m) { return static_cast<std::size_t>(m); }

/// The muscles' names in model order: "lca", "ia", "pca", "ct", "ta", the names of the JSON keys
/// and CSV columns (a_lca …). The one table of them: to_string(Muscle) reads it, and loops over
/// the muscles by position (Activations::muscle(k)) may index it.
inline constexpr std::array<const char*, 5> kMuscleNames{"lca", "ia", "pca", "ct", "ta"};

/// The muscles at positions `places` in model order (0 lca … 4 ta); throws std::out_of_range
/// for a position outside [0, 5).
inline std::vector<Muscle> muscles_at(const std::vector<int>& places) {
  std::vector<Muscle> m;
  for (int k : places) m.push_back(kMuscles.at(static_cast<std::size_t>(k)));
  return m;
}

/// The muscle's name, kMuscleNames[index_of(m)].
constexpr const char* to_string(Muscle m) { return kMuscleNames[index_of(m)]; }

/// The muscle a name denotes, in any letter case, with or without the `a_` of the CSV columns
/// ("lca", "LCA", "a_lca"); nullopt for anything else.
std::optional<Muscle> muscle_named(std::string_view name);

/// A value per muscle, indexed by Muscle (or by position in model order, for loops and for
/// code written against the std::array<T, 5> it replaces: it converts from one, and offers
/// size, begin, end and data).
template <class T>
struct PerMuscle {
  std::array<T, 5> values{};
  constexpr PerMuscle() = default;
  constexpr PerMuscle(const std::array<T, 5>& v) : values(v) {}  // NOLINT: implicit by design
  /// The five values in model order: PerMuscle<double>{0, 0, 0, 0, 0}.
  template <class... U>
    requires(sizeof...(U) == 5)
  constexpr PerMuscle(U... v) : values{static_cast<T>(v)...} {}
  constexpr T& operator[](Muscle m) { return values[index_of(m)]; }
  constexpr const T& operator[](Muscle m) const { return values[index_of(m)]; }
  /// Position k ∈ [0, 5) in model order (index_of).
  constexpr T& operator[](std::size_t k) { return values[k]; }
  constexpr const T& operator[](std::size_t k) const { return values[k]; }
  /// The values as the std::array<T, 5> of model order (for code that takes one).
  constexpr operator const std::array<T, 5>&() const { return values; }  // NOLINT: implicit by design
  constexpr operator std::array<T, 5>&() { return values; }              // NOLINT: implicit by design
  static constexpr std::size_t size() { return 5; }
  constexpr T* begin() { return values.data(); }
  constexpr T* end() { return values.data() + 5; }
  constexpr const T* begin() const { return values.data(); }
  constexpr const T* end() const { return values.data() + 5; }
  constexpr T* data() { return values.data(); }
  constexpr const T* data() const { return values.data(); }
  friend constexpr bool operator==(const PerMuscle&, const PerMuscle&) = default;
};

}  // namespace vfbeam
