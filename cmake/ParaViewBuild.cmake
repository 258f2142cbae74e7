# VTK filters (Filters/) and the ParaView plugin (Plugin/), against Debian's ParaView 5.11.
# Asking for components avoids the Qt5 development files a bare find_package(ParaView) wants;
# VTK::mpi then needs MPI::MPI_C found first (see the build notes).
find_package(MPI REQUIRED COMPONENTS C)
find_package(ParaView REQUIRED COMPONENTS RemotingServerManager VTKExtensionsCore)

find_path(TETGEN_INCLUDE_DIR tetgen.h REQUIRED)
find_library(TETGEN_LIBRARY tet REQUIRED)

paraview_plugin_scan(
  PLUGIN_FILES "${CMAKE_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS pillow_plugins
  ENABLE_BY_DEFAULT ON
  HIDE_PLUGINS_FROM_CACHE ON)

paraview_plugin_build(
  PLUGINS ${pillow_plugins}
  RUNTIME_DESTINATION bin
  LIBRARY_DESTINATION lib
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  AUTOLOAD ${pillow_plugins})
