# The plain C++17 + Eigen core: one concept per file, no VTK.
file(GLOB pillow_core_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_library(PillowCore STATIC ${pillow_core_sources})
target_include_directories(PillowCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(PillowCore PUBLIC Eigen3::Eigen Threads::Threads)
target_compile_options(PillowCore PRIVATE -Wall -Wextra)
