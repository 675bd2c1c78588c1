/// \file options.hpp
/// \brief Named, order-free compile-time options with defaults.
///
/// An option is a type derived from `option<Key, Value>`: `Key` names what is chosen, `Value`
/// is the choice. A list of options (`Options...`) is searched by key, so the user writes only
/// the options that differ from the defaults, in any order:
/// \code
///   using cfg = tps::configuration<tps::cell_order<tps::neighbours::linear_order>>;
///   cfg::kernel<3, float> k{h};               // default: Wendland C2
/// \endcode
/// `check_options<Allowed, Options...>()` turns every mistake into a readable static_assert:
/// an argument that is not an option, an option this configuration does not take, an option
/// given twice.
#pragma once

#include <type_traits>

namespace twophase_sph {

/// Base of every named option. \tparam Key a tag type naming the option. \tparam Value the choice.
template <class Key, class Value>
struct option {
  using option_key = Key;
  using option_value = Value;
};

namespace detail {
template <class Key, class Value>
std::true_type is_option_test(const option<Key, Value>*);
std::false_type is_option_test(const void*);
}  // namespace detail

/// True when T derives from some option<Key, Value>.
template <class T>
inline constexpr bool is_option_v = decltype(detail::is_option_test(static_cast<T*>(nullptr)))::value;

/// Number of options among Options... whose key is Key.
template <class Key, class... Options>
inline constexpr int count_option_v = (0 + ... + int(std::is_same_v<typename Options::option_key, Key>));

namespace detail {
template <class Key, class Default, class... Options>
struct find_option {
  using type = Default;
};
template <class Key, class Default, class First, class... Rest>
struct find_option<Key, Default, First, Rest...> {
  using type = std::conditional_t<std::is_same_v<typename First::option_key, Key>, typename First::option_value,
                                  typename find_option<Key, Default, Rest...>::type>;
};
}  // namespace detail

/// The value of the option with key Key among Options..., or Default when it is absent.
template <class Key, class Default, class... Options>
using option_value_t = typename detail::find_option<Key, Default, Options...>::type;

/// A list of option keys a configuration accepts.
template <class... Keys>
struct option_keys {};

namespace detail {
template <class Option, class Keys>
struct key_is_allowed;
template <class Option, class... Keys>
struct key_is_allowed<Option, option_keys<Keys...>>
    : std::bool_constant<(std::is_same_v<typename Option::option_key, Keys> || ...)> {};

template <class Option>
constexpr bool check_is_option() {
  static_assert(is_option_v<Option>,
                "twophase_sph: every template argument of a configuration must be a named option "
                "(tps::kernel<...>, tps::cell_order<...>, ...); a plain type was given");
  return is_option_v<Option>;
}
template <class Option, class Allowed>
constexpr bool check_allowed() {
  if constexpr (is_option_v<Option>) {
    static_assert(key_is_allowed<Option, Allowed>::value,
                  "twophase_sph: this option is not accepted by this configuration");
    return key_is_allowed<Option, Allowed>::value;
  } else {
    return false;
  }
}
template <class Option, class... Options>
constexpr bool check_unique() {
  if constexpr (is_option_v<Option> && (is_option_v<Options> && ...)) {
    constexpr bool once = count_option_v<typename Option::option_key, Options...> == 1;
    static_assert(once, "twophase_sph: the same option is given twice in one configuration");
    return once;
  } else {
    return false;
  }
}
}  // namespace detail

/// Validates Options... against the keys in Allowed (an option_keys<...>); true when valid.
template <class Allowed, class... Options>
constexpr bool check_options() {
  return (detail::check_is_option<Options>() && ...) && (detail::check_allowed<Options, Allowed>() && ...) &&
         (detail::check_unique<Options, Options...>() && ...);
}

}  // namespace twophase_sph
