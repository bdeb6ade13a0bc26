// Whether a type declares something, for the optional members of a law or scene (its keys, its
// parameter block): detected_v<Op, T> is true when Op<T> names a type. Each such member is
// then read with `if constexpr`, and a type that leaves it out gets the empty default.
#pragma once
#include <type_traits>

namespace shearcell {

namespace detect_detail {
template <class AlwaysVoid, template <class> class Op, class T>
struct detector : std::false_type {};
template <template <class> class Op, class T>
struct detector<std::void_t<Op<T>>, Op, T> : std::true_type {};
}  // namespace detect_detail

template <template <class> class Op, class T>
inline constexpr bool detected_v = detect_detail::detector<void, Op, T>::value;

}  // namespace shearcell
