cmake_minimum_required(VERSION 3.20)
project(keypose_studio VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)

# The shared JSON files (body model, default parameters) are the one source of truth for C++ and JS:
# they are embedded into the core at build time, so the core needs no file I/O to read them.
set(KEYPOSE_SHARED_DIR ${CMAKE_SOURCE_DIR}/shared)
set(KEYPOSE_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${KEYPOSE_SHARED_DIR}/body-model.json)
file(READ ${KEYPOSE_SHARED_DIR}/body-model.json KEYPOSE_BODY_MODEL_JSON)
configure_file(wasm/core/body/body_model_json.cpp.in ${KEYPOSE_GENERATED_DIR}/body_model_json.cpp @ONLY)

add_subdirectory(wasm)

if(NOT EMSCRIPTEN)
  enable_testing()
  add_subdirectory(tests)
endif()
