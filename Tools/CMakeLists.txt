# Command-line tools: pillow-cli (the `pillow check` command), built into build/bin. Reading
# the --mesh of `check` needs VTK's readers, so it is there only in the ParaView build.
add_executable(pillow-cli pillow_cli.cpp)
target_link_libraries(pillow-cli PRIVATE PillowCore)
target_compile_options(pillow-cli PRIVATE -Wall -Wextra)
if(PILLOW_WITH_PARAVIEW)
  target_sources(pillow-cli PRIVATE pillow_mesh_file.cxx)
  target_compile_definitions(pillow-cli PRIVATE PILLOW_CLI_MESH)
  target_include_directories(pillow-cli PRIVATE "${CMAKE_SOURCE_DIR}/Filters")
  target_link_libraries(pillow-cli PRIVATE PillowSplines::Filters VTK::CommonCore
    VTK::CommonDataModel VTK::IOXML VTK::IOLegacy VTK::IOGeometry VTK::IOPLY)
endif()
