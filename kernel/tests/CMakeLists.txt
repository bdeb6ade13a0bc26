find_package(GTest REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)  # only test_neighbors.cpp's independent reference
# Every test_*.cpp here: a new test is a new file.
file(GLOB SHEARCELL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(shearcell_tests ${SHEARCELL_TEST_SOURCES} ../fuzz/harness.cpp)
target_link_libraries(shearcell_tests PRIVATE shearcell_core GTest::gtest_main Eigen3::Eigen)
target_compile_definitions(shearcell_tests PRIVATE SHEARCELL_BIN="$<TARGET_FILE:shearcell>"
  SHEARCELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(shearcell_tests shearcell)
include(GoogleTest)
gtest_discover_tests(shearcell_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

# The core library passes on to its users only what its headers need: Eigen is the
# neighbour test's alone. The generated file lists shearcell_core's interface.
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/shearcell_core_interface.txt
     CONTENT "$<TARGET_PROPERTY:shearcell_core,INTERFACE_LINK_LIBRARIES>")
add_test(NAME Build.CoreLibraryDoesNotPassOnEigen
         COMMAND ${CMAKE_COMMAND} -DFILE=${CMAKE_BINARY_DIR}/shearcell_core_interface.txt -DFORBIDDEN=Eigen
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_not_in_file.cmake)
