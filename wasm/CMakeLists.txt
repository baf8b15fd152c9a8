# The analysis core: every .cpp under core/ (one function per file), no I/O, no emscripten header.
file(GLOB_RECURSE KEYPOSE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/*.cpp)
add_library(keypose_core STATIC ${KEYPOSE_CORE_SOURCES} ${KEYPOSE_GENERATED_DIR}/body_model_json.cpp
    ${KEYPOSE_GENERATED_DIR}/defaults_json.cpp)
target_include_directories(keypose_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(keypose_core PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_definitions(keypose_core PUBLIC KEYPOSE_VERSION="${PROJECT_VERSION}")
if(NOT MSVC)
  target_compile_options(keypose_core PRIVATE -Wall -Wextra -Wno-deprecated-copy)
endif()

if(EMSCRIPTEN)
  # WebAssembly SIMD (every current browser has it): the compiler vectorises the spectrogram and energy loops.
  target_compile_options(keypose_core PUBLIC -msimd128)
  # Linked twice from the same objects (emscripten 3.1.6 cannot make one module for browser and node).
  file(GLOB KEYPOSE_BINDING_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bindings/*.cpp)
  add_library(keypose_bindings OBJECT ${KEYPOSE_BINDING_SOURCES})
  target_link_libraries(keypose_bindings PUBLIC keypose_core)
  # DYNAMIC_EXECUTION=0: embind without eval/new Function, so the page runs under a CSP without unsafe-eval.
  set(KEYPOSE_WASM_LINK_FLAGS --bind -sMODULARIZE=1 -sDYNAMIC_EXECUTION=0 -sALLOW_MEMORY_GROWTH=1 -sMAXIMUM_MEMORY=4GB
      -sFILESYSTEM=0 -sDISABLE_EXCEPTION_CATCHING=1 -O3)

  add_executable(keypose_core_web $<TARGET_OBJECTS:keypose_bindings>)
  target_link_libraries(keypose_core_web PRIVATE keypose_core)
  target_link_options(keypose_core_web PRIVATE ${KEYPOSE_WASM_LINK_FLAGS} -sEXPORT_ES6=1
      -sEXPORT_NAME=createCore -sENVIRONMENT=web,worker)
  set_target_properties(keypose_core_web PROPERTIES OUTPUT_NAME keypose_core SUFFIX ".mjs"
      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

  add_executable(keypose_core_node $<TARGET_OBJECTS:keypose_bindings>)
  target_link_libraries(keypose_core_node PRIVATE keypose_core)
  target_link_options(keypose_core_node PRIVATE ${KEYPOSE_WASM_LINK_FLAGS} -sEXPORT_NAME=createCore
      -sENVIRONMENT=node)
  set_target_properties(keypose_core_node PROPERTIES OUTPUT_NAME keypose_core_node SUFFIX ".cjs"
      RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
else()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
  file(GLOB KEYPOSE_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
  add_executable(keypose ${KEYPOSE_CLI_SOURCES})
  # SQLite (Debian's libsqlite3) for `keypose index`: the archive is a database anyone can query. The CLI
  # only: the wasm core never links it (the browser reads the file with @sqlite.org/sqlite-wasm).
  find_package(SQLite3 REQUIRED)
  find_package(Threads REQUIRED)
  target_link_libraries(keypose PRIVATE keypose_core PkgConfig::SNDFILE SQLite::SQLite3 Threads::Threads)
  # build/native/keypose, as the README promises.
  set_target_properties(keypose PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
