// version() and errorCodes(): what the JS client checks the module against.
#include <emscripten/bind.h>

#include "bindings/js_convert.h"

namespace keypose::bindings {
namespace {

val version() {
  return val(std::string(KEYPOSE_VERSION));
}

val error_codes() {
  std::vector<std::string> names;
  for (ErrorCode c :
       {ErrorCode::kInvalidArgument, ErrorCode::kUnsupportedFormat, ErrorCode::kMalformedFile,
        ErrorCode::kEmptyInput, ErrorCode::kTooLarge, ErrorCode::kNotEnoughData, ErrorCode::kIoError})
    names.push_back(error_code_name(c));
  return string_array(names);
}

}  // namespace
}  // namespace keypose::bindings

EMSCRIPTEN_BINDINGS(keypose_core_info) {
  emscripten::function("version", &keypose::bindings::version);
  emscripten::function("errorCodes", &keypose::bindings::error_codes);
}
