#pragma once
/// @file member_access.hpp
/// Read and write access to private data members of the C++ classes whose complete state the
/// Python module saves (pickle of Reservoir, Controller and Env; state_codec.hpp), without
/// changing those classes.
///
/// It uses the rule that access checking does not apply to the names in an explicit template
/// instantiation: `template struct MemberAccess<Tag, &Class::member>;` hands the member pointer
/// to a friend function found through `Tag`. Each use names the member and its exact type, so a
/// renamed or retyped member fails to compile here; a new member is not seen, which the
/// bit-for-bit pickle tests (python/tests/test_state.py) catch when it changes behaviour.
/// A public save/restore API on those classes would replace this file.

namespace neurohex::python::access {

template <class Tag, typename Tag::type Pointer>
struct MemberAccess {
  friend constexpr typename Tag::type member(Tag) { return Pointer; }
};

}  // namespace neurohex::python::access

/// Declares the tag `Name` for `Class::Member` of type `Type`: `obj.*member(Name{})`.
#define NEUROHEX_PY_PRIVATE_MEMBER(Name, Class, Type, Member) \
  namespace neurohex::python::access {                        \
  struct Name {                                               \
    using type = Type Class::*;                               \
    friend constexpr type member(Name);                       \
  };                                                          \
  template struct MemberAccess<Name, &Class::Member>;         \
  }                                                           \
  static_assert(true, "NEUROHEX_PY_PRIVATE_MEMBER needs a semicolon")
