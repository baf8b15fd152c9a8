// version(), errorCodes() and coreDefaults(): what the JS client and the tests check the module against.
// coreDefaults() → {keypose, beats, sweep}: the options the bindings declare, as the core's options structs
// start them (which is shared/defaults.json, the file the app imports: tests/wasm/defaults.test.mjs).
#include <emscripten/bind.h>

#include "bindings/js_convert.h"
#include "bindings/option_declarations.h"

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

val core_defaults() {
  KeyposeOptions keypose;
  TempoOptions tempo;
  SweepOptions sweep;
  val out = val::object();
  out.set("keypose", val::object());
  out.set("beats", val::object());
  out.set("sweep", val::object());
  OptionReader keypose_report = OptionReader::reporter(out["keypose"]);
  declare_keypose_options(keypose_report, keypose);
  OptionReader tempo_report = OptionReader::reporter(out["beats"]);
  declare_tempo_options(tempo_report, tempo);
  OptionReader sweep_report = OptionReader::reporter(out["sweep"]);
  declare_sweep_options(sweep_report, sweep);
  return out;
}

}  // namespace
}  // namespace keypose::bindings

EMSCRIPTEN_BINDINGS(keypose_core_info) {
  emscripten::function("version", &keypose::bindings::version);
  emscripten::function("errorCodes", &keypose::bindings::error_codes);
  emscripten::function("coreDefaults", &keypose::bindings::core_defaults);
}
