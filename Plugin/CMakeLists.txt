# One server-manager XML file per filter, reader and writer. XML_DOCUMENTATION OFF: the help
# generation needs Qt5's development files (qhelpgenerator), which Debian's paraview-dev lacks.
file(GLOB pillow_sm_xml CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.xml")
# Menu.xml last: its entries derive from the stage filters, and the GUI looks each definition's
# base up as it registers it (a base not yet registered aborts ParaView).
list(REMOVE_ITEM pillow_sm_xml "${CMAKE_CURRENT_SOURCE_DIR}/Menu.xml")
list(APPEND pillow_sm_xml "${CMAKE_CURRENT_SOURCE_DIR}/Menu.xml")
paraview_add_plugin(PillowSplines
  VERSION "0.1"
  MODULES PillowSplines::Filters
  MODULE_FILES "${CMAKE_SOURCE_DIR}/Filters/vtk.module"
  SERVER_MANAGER_XML ${pillow_sm_xml}
  XML_DOCUMENTATION OFF)
