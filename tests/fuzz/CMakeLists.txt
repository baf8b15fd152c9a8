# The libFuzzer targets (the fuzz preset: clang 14, ASan + UBSan). The readers and the body-model code the
# magnetic-capture reader converts with are compiled once into a sanitizer library; each fuzz_<reader>.cpp is a
# small driver linked against it (the linker pulls in only the objects a driver needs).
file(GLOB KEYPOSE_FUZZ_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/wasm/core/*.cpp
     ${CMAKE_SOURCE_DIR}/wasm/core/io/*.cpp ${CMAKE_SOURCE_DIR}/wasm/core/body/*.cpp)
set(KEYPOSE_SANITIZERS -fsanitize=address,undefined)
add_library(keypose_fuzz_core STATIC ${KEYPOSE_FUZZ_CORE_SOURCES} ${KEYPOSE_GENERATED_DIR}/body_model_json.cpp)
target_include_directories(keypose_fuzz_core PUBLIC ${CMAKE_SOURCE_DIR}/wasm)
target_link_libraries(keypose_fuzz_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
# fuzzer-no-link: the coverage instrumentation libFuzzer steers by, without its main().
target_compile_options(keypose_fuzz_core PUBLIC ${KEYPOSE_SANITIZERS} PRIVATE -fsanitize=fuzzer-no-link)
target_link_options(keypose_fuzz_core PUBLIC ${KEYPOSE_SANITIZERS})

file(GLOB KEYPOSE_FUZZ_DRIVERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
foreach(driver ${KEYPOSE_FUZZ_DRIVERS})
  get_filename_component(name ${driver} NAME_WE)
  add_executable(${name} ${driver})
  target_link_libraries(${name} PRIVATE keypose_fuzz_core)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  # build/fuzz/fuzz_<reader>, where scripts/fuzz.sh runs them.
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endforeach()
