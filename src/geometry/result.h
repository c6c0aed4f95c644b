// The error type at the boundary of the geometry core.
//
// Inside the core a broken precondition is a programmer error (an assert). A
// question whose answer may not exist for user-given numbers (the dual of a
// dependent basis, the axis of a zero vector, "is this matrix a rotation?")
// returns Result<T>: either the value or an Error the scene layer turns into a
// file:line:col message. g++ 12 has no std::expected, so this is the small
// subset of it that the project uses.
#pragma once

#include <cassert>
#include <string>
#include <utility>
#include <variant>

namespace geofig::geometry {

enum class ErrorKind {
  singular_basis,      // vectors are not independent: no dual basis, no coordinates
  not_orthonormal,     // R^T R != I beyond tolerance (eq. 4.24)
  reflection,          // R^T R = I but det R = -1 (eq. 4.25, 4.26)
  zero_vector,         // an axis or direction of length zero
  not_unit,            // a quaternion or axis that should be unit is not
  inconsistent_system, // a linear system without a solution
  not_unique,          // a linear system whose solution is not unique
  dimension_mismatch,  // sizes that do not fit together
};

struct Error {
  ErrorKind kind;
  std::string message;  // what is wrong, in the words of the notes; no position
};

template <class T>
class Result {
 public:
  Result(T value) : v_(std::move(value)) {}          // NOLINT: implicit like std::expected
  Result(Error error) : v_(std::move(error)) {}      // NOLINT

  bool ok() const { return std::holds_alternative<T>(v_); }
  explicit operator bool() const { return ok(); }

  const T& value() const& { assert(ok()); return std::get<T>(v_); }
  T& value() & { assert(ok()); return std::get<T>(v_); }
  T&& value() && { assert(ok()); return std::get<T>(std::move(v_)); }
  const T& operator*() const& { return value(); }
  const T* operator->() const { return &value(); }

  const Error& error() const { assert(!ok()); return std::get<Error>(v_); }

 private:
  std::variant<T, Error> v_;
};

inline Error make_error(ErrorKind kind, std::string message) {
  return Error{kind, std::move(message)};
}

}  // namespace geofig::geometry
