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
# Passive OpenMP waits: ctest -j runs a two-thread test beside others on a busy machine, where
# libgomp's spinning barriers can stretch a 2 s test past its timeout (the bits do not depend on
# the wait policy).
gtest_discover_tests(shearcell_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 ENVIRONMENT OMP_WAIT_POLICY=passive)

# The core library passes on to its users only what its headers need: Eigen is the
# neighbour test's alone. The generated file lists shearcell_core's interface.
file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/shearcell_core_interface.txt
     CONTENT "$<TARGET_PROPERTY:shearcell_core,INTERFACE_LINK_LIBRARIES>")
add_test(NAME Build.CoreLibraryDoesNotPassOnEigen
         COMMAND ${CMAKE_COMMAND} -DFILE=${CMAKE_BINARY_DIR}/shearcell_core_interface.txt -DFORBIDDEN=Eigen
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_not_in_file.cmake)

# Includes follow the layers of kernel/src/README.md; the fixture, whose bottom layer includes
# the top one, shows that the check can fail.
add_test(NAME Build.IncludesFollowTheLayers
         COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR}/kernel/src -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
add_test(NAME Build.LayerCheckRefusesAnUpwardInclude
         COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_CURRENT_SOURCE_DIR}/layers_fixture -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(Build.LayerCheckRefusesAnUpwardInclude PROPERTIES
                     PASS_REGULAR_EXPRESSION "base/bottom.hpp: #include \"run/top.hpp\": run/ is not base/")
