# Core unit tests (GoogleTest, one ctest test per TEST), VTK filter regression tests and
# pvpython pipeline tests. Labels: core, filters, python, client_server, render, iga, asan.
# `./pillow test` runs all but asan: label render (Xvfb, Python/CMakeLists.txt) with up to
# three tries, the rest once.
find_package(GTest REQUIRED)
include(GoogleTest)

file(GLOB pillow_core_tests CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/Core/*.cpp")
add_executable(PillowCoreTests ${pillow_core_tests})
target_link_libraries(PillowCoreTests PRIVATE PillowCore GTest::gtest_main)
target_compile_definitions(PillowCoreTests PRIVATE
  PILLOW_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  PILLOW_SHARED_DIR="${CMAKE_SOURCE_DIR}/../shared")
gtest_discover_tests(PillowCoreTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)

# Core's area folders are layers (Core/CMakeLists.txt): no include runs to a later area.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME core.layering COMMAND Python3::Interpreter
  "${CMAKE_CURRENT_SOURCE_DIR}/Layout/check_core_layering.py" "${CMAKE_SOURCE_DIR}/Core" ${PILLOW_CORE_AREAS})
set_tests_properties(core.layering PROPERTIES LABELS core)

# G+Smo itself reads the files we write (Iga/gismo_client.py): pygismo, from the venv that
# `./pillow test` makes under the build folder. Label iga.
add_test(NAME iga.gismo_client COMMAND "${CMAKE_BINARY_DIR}/venv/bin/python"
  "${CMAKE_CURRENT_SOURCE_DIR}/Iga/gismo_client.py" "${CMAKE_SOURCE_DIR}" $<TARGET_FILE:pillow-cli>)
set_tests_properties(iga.gismo_client PROPERTIES LABELS iga TIMEOUT 300)
# An analysis runs on them (Iga/poisson_convergence.py): a Poisson solve with pygismo converges
# at the optimal rate; the solver is Tools/pillow_poisson.py, that of `pillow check --analysis`.
add_test(NAME iga.poisson_convergence COMMAND "${CMAKE_BINARY_DIR}/venv/bin/python"
  "${CMAKE_CURRENT_SOURCE_DIR}/Iga/poisson_convergence.py" "${CMAKE_SOURCE_DIR}")
set_tests_properties(iga.poisson_convergence PROPERTIES LABELS iga TIMEOUT 300)

if(PILLOW_WITH_PARAVIEW)
  add_subdirectory(Filters)
  add_subdirectory(Python)
endif()

# AddressSanitizer + UBSan, label `asan`, left out of `./pillow test` (its build takes 15-45 min
# on 2 shared cores); run with `./pillow test --asan` or `ctest -L asan`. A core-only build tree
# build/asan of the same sources (no VTK, so no uninstrumented VTK code in the way), then its
# unit tests and `pillow-cli check` on good and bad files. Any sanitizer report fails the test.
if(NOT PILLOW_SANITIZE)
  set(asan_dir "${CMAKE_BINARY_DIR}/asan")
  add_test(NAME asan.configure COMMAND "${CMAKE_COMMAND}" -S "${CMAKE_SOURCE_DIR}" -B "${asan_dir}"
    -G "${CMAKE_GENERATOR}" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DPILLOW_WITH_PARAVIEW=OFF -DPILLOW_SANITIZE=ON)
  add_test(NAME asan.build COMMAND "${CMAKE_COMMAND}" --build "${asan_dir}" --target PillowCoreTests pillow-cli)
  set_tests_properties(asan.configure PROPERTIES LABELS asan FIXTURES_SETUP asan_configured)
  set_tests_properties(asan.build PROPERTIES LABELS asan TIMEOUT 3600
    FIXTURES_REQUIRED asan_configured FIXTURES_SETUP asan_built)
  set(asan_env "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1"
    "UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1")
  add_test(NAME asan.core_tests COMMAND "${asan_dir}/bin/PillowCoreTests")
  add_test(NAME asan.cli_check_good COMMAND "${asan_dir}/bin/pillow-cli" check
    "${CMAKE_SOURCE_DIR}/Data/sample_solids.xml")
  # Exit code 2 with one message is the expected answer to a broken file; a sanitizer abort is not.
  add_test(NAME asan.cli_check_bad COMMAND "${asan_dir}/bin/pillow-cli" check
    "${CMAKE_SOURCE_DIR}/Testing/Data/bad/truncated.vtu")
  set_tests_properties(asan.core_tests asan.cli_check_good PROPERTIES LABELS asan
    FIXTURES_REQUIRED asan_built ENVIRONMENT "${asan_env}" TIMEOUT 1200)
  set_tests_properties(asan.cli_check_good PROPERTIES PASS_REGULAR_EXPRESSION "\"certified_positive\":true")
  set_tests_properties(asan.cli_check_bad PROPERTIES LABELS asan FIXTURES_REQUIRED asan_built
    ENVIRONMENT "${asan_env}" PASS_REGULAR_EXPRESSION "^pillow: [^\n]*truncated.vtu: [^\n]+\n$")
endif()
