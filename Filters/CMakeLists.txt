# Every vtk*.cxx here is one wrapped class of the module (thin adapters onto Core/);
# Pillow*.cxx are private helpers shared by them (not wrapped).
file(GLOB pillow_filter_sources CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}"
  "${CMAKE_CURRENT_SOURCE_DIR}/vtk*.cxx")
string(REPLACE ".cxx" "" pillow_filter_classes "${pillow_filter_sources}")
file(GLOB pillow_private_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Pillow*.cxx")
file(GLOB pillow_private_headers CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Pillow*.h")
vtk_module_add_module(PillowSplines::Filters
  CLASSES ${pillow_filter_classes}
  SOURCES ${pillow_private_sources}
  PRIVATE_HEADERS ${pillow_private_headers})
vtk_module_link(PillowSplines::Filters PRIVATE PillowCore ${TETGEN_LIBRARY})
vtk_module_include(PillowSplines::Filters PRIVATE "${TETGEN_INCLUDE_DIR}")
vtk_module_definitions(PillowSplines::Filters PRIVATE TETLIBRARY)
