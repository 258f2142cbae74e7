cmake_minimum_required(VERSION 3.16)
project(PillowSplines VERSION 0.1 LANGUAGES C CXX)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(BUILD_SHARED_LIBS ON) # ParaView plugins are shared modules
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PILLOW_WITH_PARAVIEW "Build the VTK filters and the ParaView plugin" ON)
option(PILLOW_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
if(PILLOW_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/lib")

add_subdirectory(Core)

if(PILLOW_WITH_PARAVIEW)
  include(cmake/ParaViewBuild.cmake)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(Testing)
endif()

if(EXISTS "${CMAKE_SOURCE_DIR}/Tools/CMakeLists.txt")
  add_subdirectory(Tools)
endif()
