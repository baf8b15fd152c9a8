cmake_minimum_required(VERSION 3.20)
project(keypose_studio VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(EMSCRIPTEN)
  # nlohmann-json lives in /usr/include, which must not go on emscripten's include path (it would shadow the
  # wasm libc headers): link just its folder into the build tree and include that.
  find_path(NLOHMANN_JSON_INCLUDE nlohmann/json.hpp PATHS /usr/include NO_CMAKE_FIND_ROOT_PATH REQUIRED)
  set(KEYPOSE_THIRD_PARTY_INCLUDE ${CMAKE_BINARY_DIR}/third_party_include)
  file(MAKE_DIRECTORY ${KEYPOSE_THIRD_PARTY_INCLUDE})
  file(CREATE_LINK ${NLOHMANN_JSON_INCLUDE}/nlohmann ${KEYPOSE_THIRD_PARTY_INCLUDE}/nlohmann SYMBOLIC)
  add_library(nlohmann_json_headers INTERFACE)
  target_include_directories(nlohmann_json_headers SYSTEM INTERFACE ${KEYPOSE_THIRD_PARTY_INCLUDE})
  add_library(nlohmann_json::nlohmann_json ALIAS nlohmann_json_headers)
else()
  find_package(nlohmann_json 3 REQUIRED)
endif()

# The shared JSON files (body model, default parameters) are the one source of truth for C++ and JS:
# they are embedded into the core at build time, so the core needs no file I/O to read them.
set(KEYPOSE_SHARED_DIR ${CMAKE_SOURCE_DIR}/shared)
set(KEYPOSE_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${KEYPOSE_SHARED_DIR}/body-model.json)
file(READ ${KEYPOSE_SHARED_DIR}/body-model.json KEYPOSE_BODY_MODEL_JSON)
configure_file(wasm/core/body/body_model_json.cpp.in ${KEYPOSE_GENERATED_DIR}/body_model_json.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${KEYPOSE_SHARED_DIR}/defaults.json)
file(READ ${KEYPOSE_SHARED_DIR}/defaults.json KEYPOSE_DEFAULTS_JSON)
configure_file(wasm/core/defaults/defaults_json.cpp.in ${KEYPOSE_GENERATED_DIR}/defaults_json.cpp @ONLY)

# ccache, when installed (scripts/setup.sh installs it), compiles each unchanged source once: rebuilds, a second
# checkout and a CI run on a machine that built before reuse the objects. Its base dir is the checkout, so paths
# are hashed relative to it and another clone of the same sources hits the same cache (also for a bare
# `cmake --build`, which the scripts do not wrap). The sloppiness lets it cache the compiles that use the tests'
# precompiled header (ccache's manual, "Precompiled headers").
find_program(KEYPOSE_CCACHE ccache)
if(KEYPOSE_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER env CCACHE_BASEDIR=${CMAKE_SOURCE_DIR} CCACHE_NOHASHDIR=1
      CCACHE_SLOPPINESS=pch_defines,time_macros ${KEYPOSE_CCACHE})
endif()

# The fuzz preset (clang 14, sanitizers) builds only the readers and their libFuzzer drivers.
option(KEYPOSE_FUZZ "Build the libFuzzer targets of tests/fuzz instead of the core, CLI and tests" OFF)
if(KEYPOSE_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(wasm)

if(NOT EMSCRIPTEN)
  enable_testing()
  add_subdirectory(tests)
endif()
