// Error{code, message} and Result<T>: how every reader and stage reports bad input.
// Broken invariants (programmer errors) assert instead; no exception crosses the WASM boundary.
#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace keypose {

// A closed list, mirrored by web/src/core/error-codes.js (a node test checks that they agree).
enum class ErrorCode {
  kInvalidArgument,    // an option or argument out of range, wrong shape
  kUnsupportedFormat,  // bytes that no reader recognises
  kMalformedFile,      // a recognised format whose content is wrong (truncated, inconsistent counts)
  kEmptyInput,         // nothing to analyse: no frames, no samples, no markers
  kTooLarge,           // refused before allocation: the input would exhaust memory
  kNotEnoughData,      // valid input too short or too sparse for the stage
  kIoError,            // CLI only: a file could not be read or written
};

const char* error_code_name(ErrorCode code);

struct Error {
  ErrorCode code;
  std::string message;
};

template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : state_(std::move(value)) {}      // NOLINT: implicit by design, `return value;`
  Result(Error error) : state_(std::move(error)) {}  // NOLINT

  bool ok() const { return std::holds_alternative<T>(state_); }
  explicit operator bool() const { return ok(); }

  const T& value() const& {
    assert(ok());
    return std::get<T>(state_);
  }
  T& value() & {
    assert(ok());
    return std::get<T>(state_);
  }
  T&& value() && {
    assert(ok());
    return std::get<T>(std::move(state_));
  }
  const T& operator*() const& { return value(); }
  T& operator*() & { return value(); }
  const T* operator->() const { return &value(); }
  T* operator->() { return &value(); }

  const Error& error() const {
    assert(!ok());
    return std::get<Error>(state_);
  }

 private:
  std::variant<T, Error> state_;
};

inline Error make_error(ErrorCode code, std::string message) {
  return Error{code, std::move(message)};
}

}  // namespace keypose
