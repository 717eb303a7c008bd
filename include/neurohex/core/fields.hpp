#pragma once
/// @file fields.hpp
/// NEUROHEX_FIELDS(a, b, c) declares a Params struct's field list once, under the fields' own
/// names; it is the same as writing
/// @code
///   template <class V>
///   void visit_fields(V& v) { v("a", a); v("b", b); v("c", c); }
/// @endcode
/// which is what loading, saving, the sweep grids and the Python dicts walk (core/config.hpp).
/// A struct whose YAML key differs from a member's name writes its visit_fields by hand.
/// Up to 256 fields (four levels of rescanning, 4⁴).

// Rescans its argument 4⁴ times, so that the deferred NEUROHEX_FIELDS_AGAIN_ below expands.
#define NEUROHEX_FIELDS_EXPAND_(...) \
  NEUROHEX_FIELDS_EXPAND3_(          \
      NEUROHEX_FIELDS_EXPAND3_(NEUROHEX_FIELDS_EXPAND3_(NEUROHEX_FIELDS_EXPAND3_(__VA_ARGS__))))
#define NEUROHEX_FIELDS_EXPAND3_(...) \
  NEUROHEX_FIELDS_EXPAND2_(           \
      NEUROHEX_FIELDS_EXPAND2_(NEUROHEX_FIELDS_EXPAND2_(NEUROHEX_FIELDS_EXPAND2_(__VA_ARGS__))))
#define NEUROHEX_FIELDS_EXPAND2_(...) \
  NEUROHEX_FIELDS_EXPAND1_(           \
      NEUROHEX_FIELDS_EXPAND1_(NEUROHEX_FIELDS_EXPAND1_(NEUROHEX_FIELDS_EXPAND1_(__VA_ARGS__))))
#define NEUROHEX_FIELDS_EXPAND1_(...) __VA_ARGS__

#define NEUROHEX_FIELDS_PARENS_ ()
#define NEUROHEX_FIELDS_ONE_(field) neurohex_visitor_(#field, field);
#define NEUROHEX_FIELDS_STEP_(field, ...) \
  NEUROHEX_FIELDS_ONE_(field)             \
  __VA_OPT__(NEUROHEX_FIELDS_AGAIN_ NEUROHEX_FIELDS_PARENS_(__VA_ARGS__))
#define NEUROHEX_FIELDS_AGAIN_() NEUROHEX_FIELDS_STEP_

#define NEUROHEX_FIELDS(...)                                    \
  template <class NeurohexVisitor>                              \
  void visit_fields(NeurohexVisitor& neurohex_visitor_) {       \
    NEUROHEX_FIELDS_EXPAND_(NEUROHEX_FIELDS_STEP_(__VA_ARGS__)) \
  }
