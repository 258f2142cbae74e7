# Core unit tests (GoogleTest, one ctest test per TEST), VTK filter regression tests and
# pvpython pipeline tests.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB pillow_core_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Core/*.cpp")
add_executable(PillowCoreTests ${pillow_core_tests})
target_link_libraries(PillowCoreTests PRIVATE PillowCore GTest::gtest_main)
target_compile_definitions(PillowCoreTests PRIVATE
  PILLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  PILLOW_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
gtest_discover_tests(PillowCoreTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

if(PILLOW_WITH_PARAVIEW)
  add_subdirectory(Filters)
  add_subdirectory(Python)
endif()
