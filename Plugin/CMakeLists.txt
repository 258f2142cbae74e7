# One server-manager XML file per filter, reader and writer.
file(GLOB pillow_sm_xml CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.xml")
# PillowSolids.xml and Menu.xml last: they build on the stage filters (subproxies, base
# proxies), and the GUI looks each definition's base up as it registers it (a base not yet
# registered aborts ParaView).
foreach(last IN ITEMS PillowSolids.xml Menu.xml)
  list(REMOVE_ITEM pillow_sm_xml "${CMAKE_CURRENT_SOURCE_DIR}/${last}")
  list(APPEND pillow_sm_xml "${CMAKE_CURRENT_SOURCE_DIR}/${last}")
endforeach()
# The GUI's "?" help pages, built by ParaView from the XML <Documentation>, need Qt's help
# generator as a CMake package (Qt5 Help: Debian qttools5-dev; qhelpgenerator-qt5 alone is not
# enough) and xmlpatterns (qtxmlpatterns5-dev-tools). Where either is missing, the plugin is
# built without them, quietly; PILLOW_HELP_PAGES=OFF leaves them out anyway.
option(PILLOW_HELP_PAGES "Build the GUI's help pages when Qt's help tools are there" ON)
set(pillow_help_pages OFF)
if(PILLOW_HELP_PAGES)
  find_package(Qt5 QUIET COMPONENTS Help)
  find_program(PILLOW_XMLPATTERNS NAMES xmlpatterns-qt5 xmlpatterns)
  if(TARGET Qt5::qhelpgenerator AND PILLOW_XMLPATTERNS)
    set(pillow_help_pages ON)
  endif()
endif()
paraview_add_plugin(PillowSplines
  VERSION "0.1"
  MODULES PillowSplines::Filters
  MODULE_FILES "${CMAKE_SOURCE_DIR}/Filters/vtk.module"
  SERVER_MANAGER_XML ${pillow_sm_xml}
  XML_DOCUMENTATION ${pillow_help_pages})
