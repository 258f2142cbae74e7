# The plain C++17 + Eigen core, no VTK: one folder per area, one concept per file. The areas
# are layers, each including only those before it in this list (test core.layering checks it),
# and a file includes another as "area/Concept.h".
set(pillow_core_areas base spline mesh layout segmentation parameterization partition validity
  analysis fitting io)
set(pillow_core_sources)
foreach(area IN LISTS pillow_core_areas)
  file(GLOB area_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${area}/*.cpp")
  list(APPEND pillow_core_sources ${area_sources})
endforeach()
add_library(PillowCore STATIC ${pillow_core_sources})
target_include_directories(PillowCore PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(PillowCore PUBLIC Eigen3::Eigen Threads::Threads)
target_compile_options(PillowCore PRIVATE -Wall -Wextra)
set(PILLOW_CORE_AREAS "${pillow_core_areas}" PARENT_SCOPE)
