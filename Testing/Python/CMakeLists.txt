# pvpython pipeline tests. test_*.py run under pvpython + pytest (no display needed);
# cs_*.py the same against a pvserver; render_*.py (and the GUI test below) under Xvfb, label
# render: the one label `./pillow test` lets retry (up to three tries, each retry named in its
# output), since about 1-3 % of X connections to Xvfb fail at random here. Only tests that
# render under Xvfb carry label render; every other test has to pass the first time.
set(pillow_plugin "${CMAKE_BINARY_DIR}/lib/paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins/PillowSplines/PillowSplines.so")
set(pillow_py_env
  "PILLOW_PLUGIN=${pillow_plugin}"
  "PILLOW_SOURCE_DIR=${CMAKE_SOURCE_DIR}"
  "PILLOW_SHARED_DIR=${CMAKE_SOURCE_DIR}/../shared"
  "PILLOW_BIN=${CMAKE_BINARY_DIR}/bin"
  "PILLOW_BUILD_DIR=${CMAKE_BINARY_DIR}"
  "PILLOW_TEST_OUT=${CMAKE_BINARY_DIR}/Testing/out")

file(GLOB pillow_py_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(test_file IN LISTS pillow_py_tests)
  get_filename_component(name "${test_file}" NAME_WE)
  add_test(NAME python.${name}
    COMMAND ParaView::pvpython -m pytest -q -p no:cacheprovider "${test_file}")
  set_tests_properties(python.${name} PROPERTIES ENVIRONMENT "${pillow_py_env}" LABELS python
    TIMEOUT 600)
endforeach()

# Client-server tests: cs_*.py under pvpython + pytest, each starting its own pvserver on a
# free localhost port (pvserver_session.py) and loading the plugin there.
file(GLOB pillow_cs_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cs_*.py")
foreach(test_file IN LISTS pillow_cs_tests)
  get_filename_component(name "${test_file}" NAME_WE)
  add_test(NAME client_server.${name}
    COMMAND ParaView::pvpython -m pytest -q -p no:cacheprovider "${test_file}")
  set_tests_properties(client_server.${name} PROPERTIES
    ENVIRONMENT "${pillow_py_env};PILLOW_PVSERVER=$<TARGET_FILE:ParaView::pvserver>"
    LABELS "python;client_server" TIMEOUT 600)
endforeach()

find_program(XVFB Xvfb REQUIRED)
set(pillow_with_xvfb "${PROJECT_SOURCE_DIR}/Tools/with-xvfb")
file(GLOB pillow_render_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/render_*.py")
foreach(test_file IN LISTS pillow_render_tests)
  get_filename_component(name "${test_file}" NAME_WE)
  add_test(NAME render.${name}
    COMMAND "${pillow_with_xvfb}" $<TARGET_FILE:ParaView::pvbatch> "${test_file}")
  set_tests_properties(render.${name} PROPERTIES ENVIRONMENT "${pillow_py_env}" LABELS render
    TIMEOUT 600)
endforeach()

# The ParaView GUI itself loads the plugin (Plugin Manager path) and runs a filter.
find_program(PARAVIEW_GUI paraview)
if(PARAVIEW_GUI)
  add_test(NAME gui.plugin_loads
    COMMAND "${pillow_with_xvfb}" "${PARAVIEW_GUI}"
      "--script=${CMAKE_CURRENT_SOURCE_DIR}/gui_plugin.py" --exit)
  set_tests_properties(gui.plugin_loads PROPERTIES ENVIRONMENT "${pillow_py_env}" LABELS render
    PASS_REGULAR_EXPRESSION "GUI-OK 189" TIMEOUT 300)
endif()
