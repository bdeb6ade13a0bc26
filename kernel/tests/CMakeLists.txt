find_package(GTest REQUIRED)
add_executable(shearcell_tests
  test_contact_law.cpp
  test_collision.cpp
  test_energy.cpp
  test_oblique.cpp
  test_walls.cpp
  test_neighbors.cpp
  test_resume.cpp
  test_config.cpp
  test_no_alloc.cpp
  test_pair_pass.cpp
  test_near_list.cpp
  test_accuracy.cpp
  test_subnormal.cpp
  test_keys.cpp
  test_extremes.cpp
  test_integrity.cpp
  test_checkpoint.cpp
  test_unstable.cpp
  test_json_reader.cpp
  test_fuzz_regressions.cpp
  ../fuzz/harness.cpp)
target_link_libraries(shearcell_tests PRIVATE shearcell_core GTest::gtest_main)
target_compile_definitions(shearcell_tests PRIVATE SHEARCELL_BIN="$<TARGET_FILE:shearcell>"
  SHEARCELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(shearcell_tests shearcell)
include(GoogleTest)
gtest_discover_tests(shearcell_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
