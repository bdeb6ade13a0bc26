find_package(GTest REQUIRED)
# Every test_*.cpp here: a new test is a new file.
file(GLOB SHEARCELL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(shearcell_tests ${SHEARCELL_TEST_SOURCES} ../fuzz/harness.cpp)
target_link_libraries(shearcell_tests PRIVATE shearcell_core GTest::gtest_main)
target_compile_definitions(shearcell_tests PRIVATE SHEARCELL_BIN="$<TARGET_FILE:shearcell>"
  SHEARCELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(shearcell_tests shearcell)
include(GoogleTest)
gtest_discover_tests(shearcell_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

