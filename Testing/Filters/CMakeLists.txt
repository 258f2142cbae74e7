# VTK filter regression tests: every Test*.cxx here goes into one GoogleTest executable
# linked against the filter module (ctest test per TEST).
file(GLOB pillow_filter_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Test*.cxx")
if(pillow_filter_tests)
  add_executable(PillowFilterTests ${pillow_filter_tests})
  target_link_libraries(PillowFilterTests PRIVATE PillowSplines::Filters PillowCore
    VTK::CommonCore VTK::CommonDataModel VTK::IOXML VTK::FiltersCore GTest::gtest_main)
  target_include_directories(PillowFilterTests PRIVATE "${CMAKE_SOURCE_DIR}/Filters")
  target_compile_definitions(PillowFilterTests PRIVATE
    PILLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    PILLOW_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
  gtest_discover_tests(PillowFilterTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS filters)
endif()
