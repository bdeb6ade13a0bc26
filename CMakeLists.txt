cmake_minimum_required(VERSION 3.18)
project(shearcell VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# -ffp-contract=off: results must not depend on whether the compiler fuses a*b+c.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG -march=x86-64-v3 -fno-math-errno -fno-trapping-math -ffp-contract=off -fno-tree-slp-vectorize")
add_compile_options(-Wall -Wextra)

# Sanitizer and fuzzing builds (docs/faults.md): kernel/sanitize.sh, kernel/fuzz/run.sh.
option(SHEARCELL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(SHEARCELL_FUZZ "Build the libFuzzer targets of kernel/fuzz (clang; implies SHEARCELL_SANITIZE)" OFF)
if(SHEARCELL_SANITIZE OR SHEARCELL_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SHEARCELL_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

find_package(HDF5 REQUIRED COMPONENTS C)
find_package(nlohmann_json 3 REQUIRED)

set(VERSION_CPP ${CMAKE_BINARY_DIR}/generated/version.cpp)
add_custom_target(git_revision
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${VERSION_CPP} -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${VERSION_CPP})

# Every scene is its own world/scene_<name>.cpp: a new scene is a new file (and its entry in
# world/scenes.hpp).
file(GLOB SHEARCELL_SCENE_SOURCES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/kernel/src/world/scene_*.cpp)
add_library(shearcell_core STATIC
  # by layer, bottom to top (kernel/src/README.md)
  kernel/src/base/interrupt.cpp
  kernel/src/model/derived.cpp
  kernel/src/model/walls.cpp
  kernel/src/numerics/neighbor.cpp
  kernel/src/world/config.cpp
  kernel/src/world/scene.cpp
  ${SHEARCELL_SCENE_SOURCES}
  kernel/src/io/config.cpp
  kernel/src/io/keys.cpp
  kernel/src/io/key_rules.cpp
  kernel/src/io/key_reader.cpp
  kernel/src/io/key_schema.cpp
  kernel/src/io/key_markdown.cpp
  kernel/src/io/json_reader.cpp
  kernel/src/io/h5md_writer.cpp
  kernel/src/io/lammps_export.cpp
  kernel/src/io/checkpoint.cpp
  kernel/src/io/os_file.cpp
  kernel/src/io/output_path.cpp
  kernel/src/io/result_file.cpp
  kernel/src/io/sha256.cpp
  kernel/src/run/stepper.cpp
  kernel/src/run/simulation.cpp
  kernel/src/run/bench.cpp
  ${VERSION_CPP})
add_dependencies(shearcell_core git_revision)
target_include_directories(shearcell_core PUBLIC kernel/src ${HDF5_INCLUDE_DIRS})
target_link_libraries(shearcell_core PUBLIC ${HDF5_C_LIBRARIES} nlohmann_json::nlohmann_json)
# numerics.threads (kernel/src/numerics/chunks.hpp). Without OpenMP the chunks run in turn
# on one thread and give the same bits, so the sanitizer and fuzzing builds leave it out.
option(SHEARCELL_OPENMP "Threads within one run (numerics.threads) through OpenMP" ON)
if(SHEARCELL_OPENMP AND NOT SHEARCELL_SANITIZE AND NOT SHEARCELL_FUZZ)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
  target_link_libraries(shearcell_core PUBLIC OpenMP::OpenMP_CXX)
endif()

add_executable(shearcell kernel/src/run/main.cpp)
target_link_libraries(shearcell PRIVATE shearcell_core)
# `shearcell --version` names the build: its type and the options that change its code
set(SHEARCELL_BUILD "${CMAKE_BUILD_TYPE}")
if(SHEARCELL_SANITIZE OR SHEARCELL_FUZZ)
  string(APPEND SHEARCELL_BUILD ", ASan+UBSan")
endif()
if(SHEARCELL_OPENMP AND NOT SHEARCELL_SANITIZE AND NOT SHEARCELL_FUZZ)
  string(APPEND SHEARCELL_BUILD ", OpenMP")
endif()
string(APPEND SHEARCELL_BUILD ", ${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}")
target_compile_definitions(shearcell PRIVATE SHEARCELL_BUILD="${SHEARCELL_BUILD}")

if(SHEARCELL_FUZZ)
  add_subdirectory(kernel/fuzz)
endif()

option(SHEARCELL_TESTS "Build the kernel's unit tests" ON)
if(SHEARCELL_TESTS)
  enable_testing()
  add_subdirectory(kernel/tests)
endif()
