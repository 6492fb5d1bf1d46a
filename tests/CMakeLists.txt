include(GoogleTest)

# One test executable per source file, so one suite's failure to build or run stays its own.
# Optional further arguments are libraries the directory's tests link besides hyposcope_core,
# e.g. hyposcope_add_test_dir(render hyposcope_render).
function(hyposcope_add_test_dir dir)
  file(GLOB test_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/test_*.cpp)
  foreach(src ${test_sources})
    get_filename_component(name ${src} NAME_WE)
    set(target ${dir}_${name})
    add_executable(${target} ${src})
    target_link_libraries(${target} PRIVATE hyposcope_core ${ARGN} GTest::gtest GTest::gtest_main Threads::Threads)
    # Tests may include core/src and render/src internals (the search engine pieces, the glyph
    # atlas) to check them directly.
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/core/src
                                                 ${CMAKE_SOURCE_DIR}/render/src)
    target_compile_definitions(${target} PRIVATE
      HYPOSCOPE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
      HYPOSCOPE_BINARY_DIR="${CMAKE_BINARY_DIR}"
      HYPOSCOPE_CLI="$<TARGET_FILE:hyposcope>")
    add_dependencies(${target} hyposcope)
    set_target_properties(${target} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
    gtest_discover_tests(${target} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
  endforeach()
endfunction()

hyposcope_add_test_dir(core)
hyposcope_add_test_dir(render hyposcope_render)
hyposcope_add_test_dir(server hyposcope_server hyposcope_render PkgConfig::HTTPLIB)
# The signal and fault tests start the real executable.
foreach(t IN ITEMS server_test_server_signals server_test_server_faults)
  target_compile_definitions(${t} PRIVATE HYPOSCOPE_SERVER="$<TARGET_FILE:hyposcope-server>")
  add_dependencies(${t} hyposcope-server)
endforeach()
hyposcope_add_test_dir(viewer hyposcope_viewer_logic)

# core/ stays pure: no GL, GLFW, EGL, ImGui or HTTP header may be included under core/.
add_test(NAME core_purity
         COMMAND ${CMAKE_COMMAND} -DSCAN_DIR=${CMAKE_SOURCE_DIR}/core -P ${CMAKE_SOURCE_DIR}/cmake/CheckCorePurity.cmake)
# The check itself must be able to fail: run it on a fixture that includes a forbidden header.
add_test(NAME core_purity_detects_violation
         COMMAND ${CMAKE_COMMAND} -DSCAN_DIR=${CMAKE_CURRENT_SOURCE_DIR}/data/purity_violation -P ${CMAKE_SOURCE_DIR}/cmake/CheckCorePurity.cmake)
set_tests_properties(core_purity_detects_violation PROPERTIES WILL_FAIL TRUE)

# The web inspector in headless Chromium (tests/web/run.sh: npm ci, a server on a free port).
add_test(NAME web_inspector
         COMMAND ${CMAKE_SOURCE_DIR}/tests/web/run.sh $<TARGET_FILE:hyposcope-server> ${CMAKE_SOURCE_DIR}
                 ${CMAKE_BINARY_DIR}/tests/web-output)
set_tests_properties(web_inspector PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)
# The scripted viewer test runs the real hyposcope-viewer under xvfb-run.
if(TARGET viewer_test_viewer_script)
  if(TARGET hyposcope-viewer)
    target_compile_definitions(viewer_test_viewer_script PRIVATE HYPOSCOPE_VIEWER="$<TARGET_FILE:hyposcope-viewer>")
    add_dependencies(viewer_test_viewer_script hyposcope-viewer)
  else()
    target_compile_definitions(viewer_test_viewer_script PRIVATE HYPOSCOPE_VIEWER="/nonexistent/hyposcope-viewer")
  endif()
endif()
