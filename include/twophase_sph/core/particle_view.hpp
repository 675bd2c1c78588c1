/// \file particle_view.hpp
/// \brief particle_view: a trivially copyable bundle of raw pointers to the fields of a
///        particle_set, captured by value in host/device functors.
///
/// Access is through the free functions `load<Tag>(view, i)`, `store<Tag>(view, i, value)` and
/// `ref<Tag>(view, i)` (scalar fields), so that no `.template` is needed in generic code.
#pragma once

#include "twophase_sph/core/fields.hpp"
#include "twophase_sph/core/macros.hpp"
#include "twophase_sph/core/vector.hpp"

#include <type_traits>

namespace twophase_sph {

namespace detail {
/// The raw pointers of one field: one per component (structure of arrays); pointers to const
/// in a read-only view.
template <class Tag, int Dim, class Real, bool ReadOnly = false>
struct field_slot {
  using value_type = std::conditional_t<ReadOnly, const component_t<Tag, Dim, Real>, component_t<Tag, Dim, Real>>;
  value_type* component[extent_v<Tag, Dim>];
};
}  // namespace detail

template <int Dim, class Real, class Fields, bool ReadOnly = false>
struct particle_view;

/// Raw pointers to every field of `Fields` plus the particle count.
/// \tparam Dim 2 or 3.  \tparam Real float or double.  \tparam Fields a field_list of unique tags.
/// \tparam ReadOnly true: pointers to const (a view of a const particle_set): `load` works,
///         `store` and `ref` used for writing do not compile.
/// The pointers refer to the memory of the particle_set that made the view; a reorder or resize
/// of that set invalidates the view (make a new one).
template <int Dim, class Real, class... Tags, bool ReadOnly>
struct particle_view<Dim, Real, field_list<Tags...>, ReadOnly> : detail::field_slot<Tags, Dim, Real, ReadOnly>... {
  static_assert(Dim == 2 || Dim == 3, "twophase_sph: Dim must be 2 or 3");
  static_assert(std::is_floating_point_v<Real>, "twophase_sph: Real must be a floating-point type");
  static_assert(fields_are_unique<field_list<Tags...>>::value,
                "twophase_sph: a field tag appears twice in the field_list of a particle_view");
  static constexpr int dim = Dim;
  using real_type = Real;
  using fields = field_list<Tags...>;
  static constexpr bool read_only = ReadOnly;

  int size = 0;  ///< number of particles

  /// Pointer to component c of field Tag.
  template <class Tag>
  TWOPHASE_SPH_FORCEINLINE auto* data(int c = 0) const {
    static_assert(has_field_v<Tag, fields>, "twophase_sph: this particle_view has no such field");
    return static_cast<const detail::field_slot<Tag, Dim, Real, ReadOnly>&>(*this).component[c];
  }
};

/// Value of field Tag for particle i: a vec<Dim, Real> for vector fields, the scalar otherwise.
template <class Tag, class View>
TWOPHASE_SPH_FORCEINLINE auto load(const View& v, int i) {
  constexpr int n = extent_v<Tag, View::dim>;
  if constexpr (n == 1) {
    return v.template data<Tag>()[i];
  } else {
    vec<View::dim, component_t<Tag, View::dim, typename View::real_type>> out;
    for (int c = 0; c < n; ++c) out[c] = v.template data<Tag>(c)[i];
    return out;
  }
}

/// Writes `value` into field Tag of particle i.
template <class Tag, class View, class Value>
TWOPHASE_SPH_FORCEINLINE void store(const View& v, int i, const Value& value) {
  constexpr int n = extent_v<Tag, View::dim>;
  if constexpr (n == 1) {
    v.template data<Tag>()[i] = value;
  } else {
    for (int c = 0; c < n; ++c) v.template data<Tag>(c)[i] = value[c];
  }
}

/// Reference to the scalar field Tag of particle i.
template <class Tag, class View>
TWOPHASE_SPH_FORCEINLINE auto& ref(const View& v, int i) {
  static_assert(extent_v<Tag, View::dim> == 1, "twophase_sph: ref<Tag> needs a scalar field; use load/store");
  return v.template data<Tag>()[i];
}

}  // namespace twophase_sph
