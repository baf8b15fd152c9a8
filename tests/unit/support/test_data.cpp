#include "support/test_data.h"

#include <sys/stat.h>
#include <cstdlib>
#include <fstream>
#include <iterator>

namespace keypose::testing {

namespace {
bool exists(const std::string& path) {
  struct stat st;
  return stat(path.c_str(), &st) == 0;
}
}  // namespace

std::string data_dir() {
  if (const char* env = std::getenv("KEYPOSE_DATA"); env && *env) return exists(env) ? env : "";
  const std::string fallback = std::string(KEYPOSE_SOURCE_DIR) + "/../shared/data";
  return exists(fallback) ? fallback : "";
}

std::string data_path(const std::string& relative) {
  const std::string dir = data_dir();
  if (dir.empty()) return "";
  const std::string path = dir + "/" + relative;
  return exists(path) ? path : "";
}

std::vector<std::uint8_t> read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool data_required() {
  const char* env = std::getenv("KEYPOSE_REQUIRE_DATA");
  return env && std::string(env) == "1";
}

}  // namespace keypose::testing
