// Errors as values at every boundary with the outside world (files, datasets, user input).
// Exceptions are reserved for programmer errors (a violated precondition inside the library).
#pragma once

#include <cassert>
#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace hyposcope {

enum class ErrorKind {
  Io,           // the file could not be opened, read or written
  Parse,        // the bytes are not in the expected syntax
  Invalid,      // syntactically fine, semantically wrong (negative resolution, NaN, ...)
  TooLarge,     // refused before allocating: above a documented size limit
  Unsupported,  // a valid feature this reader does not implement
  Version,      // a format version this reader does not know
  Corrupt,      // a damaged binary file (bad checksum, truncated frame)
};

const char* errorKindName(ErrorKind kind);

struct Error {
  ErrorKind kind = ErrorKind::Invalid;
  std::string message;  // names the file, the line or field, and what was expected

  [[nodiscard]] std::string describe() const { return std::string(errorKindName(kind)) + ": " + message; }
};

[[nodiscard]] inline Error makeError(ErrorKind kind, std::string message) {
  return Error{kind, std::move(message)};
}

// A value or an Error. Reading value() of an error is a programmer error and throws.
template <class T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}          // NOLINT(google-explicit-constructor)
  Result(Error error) : v_(std::move(error)) {}      // NOLINT(google-explicit-constructor)

  [[nodiscard]] bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  [[nodiscard]] T& value() & { check(); return std::get<0>(v_); }
  [[nodiscard]] const T& value() const& { check(); return std::get<0>(v_); }
  [[nodiscard]] T&& value() && { check(); return std::get<0>(std::move(v_)); }
  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

  [[nodiscard]] const Error& error() const {
    if (ok()) throw std::logic_error("Result::error() called on a value");
    return std::get<1>(v_);
  }

 private:
  void check() const {
    if (!ok()) throw std::logic_error("Result::value() called on an error: " + std::get<1>(v_).describe());
  }
  std::variant<T, Error> v_;
};

template <>
class [[nodiscard]] Result<void> {
 public:
  Result() = default;
  Result(Error error) : error_(std::move(error)), ok_(false) {}  // NOLINT(google-explicit-constructor)
  [[nodiscard]] bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  [[nodiscard]] const Error& error() const {
    if (ok_) throw std::logic_error("Result<void>::error() called on success");
    return error_;
  }

 private:
  Error error_;
  bool ok_ = true;
};

}  // namespace hyposcope
