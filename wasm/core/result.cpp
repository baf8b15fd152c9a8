#include "core/result.h"

namespace keypose {

const char* error_code_name(ErrorCode code) {
  switch (code) {
    case ErrorCode::kInvalidArgument:
      return "invalid_argument";
    case ErrorCode::kUnsupportedFormat:
      return "unsupported_format";
    case ErrorCode::kMalformedFile:
      return "malformed_file";
    case ErrorCode::kEmptyInput:
      return "empty_input";
    case ErrorCode::kTooLarge:
      return "too_large";
    case ErrorCode::kNotEnoughData:
      return "not_enough_data";
    case ErrorCode::kIoError:
      return "io_error";
  }
  return "unknown";
}

}  // namespace keypose
