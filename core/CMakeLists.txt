# hyposcope_core: the planner, the trace and everything a picture is computed from.
# It must never include GL, GLFW, EGL, ImGui or HTTP headers (checked by the core_purity test).

# yaml-cpp reads ROS map YAML (core/src/world/ros_map_yaml.cpp), as map_server does. Debian 12's
# 0.7 names its target yaml-cpp; 0.8 adds yaml-cpp::yaml-cpp.
find_package(yaml-cpp REQUIRED)
if(TARGET yaml-cpp::yaml-cpp)
  set(HYPOSCOPE_YAML_CPP yaml-cpp::yaml-cpp)
else()
  set(HYPOSCOPE_YAML_CPP yaml-cpp)
endif()

# Text in pictures: DejaVu Sans (fonts-dejavu-core) set with FreeType (libfreetype-dev). The font
# file is embedded by core/src/scene/font_data.cpp, so its path matters only at build time.
find_package(Freetype REQUIRED)
find_file(HYPOSCOPE_FONT_FILE DejaVuSans.ttf PATHS /usr/share/fonts/truetype/dejavu NO_DEFAULT_PATH)
if(NOT HYPOSCOPE_FONT_FILE)
  message(FATAL_ERROR "DejaVuSans.ttf not found: install fonts-dejavu-core (tools/install-deps.sh does)")
endif()

file(GLOB_RECURSE HYPOSCOPE_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(hyposcope_core STATIC ${HYPOSCOPE_CORE_SOURCES})
target_include_directories(hyposcope_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                          PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(hyposcope_core PUBLIC nlohmann_json::nlohmann_json
                                     PRIVATE PNG::PNG PkgConfig::ZSTD Threads::Threads ${HYPOSCOPE_YAML_CPP}
                                             Freetype::Freetype)
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/scene/font_data.cpp PROPERTIES
  COMPILE_DEFINITIONS HYPOSCOPE_FONT_FILE="${HYPOSCOPE_FONT_FILE}"
  OBJECT_DEPENDS ${HYPOSCOPE_FONT_FILE})
target_compile_definitions(hyposcope_core PRIVATE
  HYPOSCOPE_VERSION="${PROJECT_VERSION}"
  HYPOSCOPE_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# generated/hyposcope_git_rev.h, refreshed at every build; only build_info.cpp includes it.
set(HYPOSCOPE_GIT_REV_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/hyposcope_git_rev.h)
add_custom_target(hyposcope_git_rev
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${HYPOSCOPE_GIT_REV_HEADER}
          -P ${CMAKE_SOURCE_DIR}/cmake/GitRevision.cmake
  BYPRODUCTS ${HYPOSCOPE_GIT_REV_HEADER}
  COMMENT "Reading the git revision")
add_dependencies(hyposcope_core hyposcope_git_rev)
target_include_directories(hyposcope_core PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

# The dataset generator must write the same bytes on every machine (docs/datasets.md,
# "Reproducibility"): no fused multiply-add contraction, which GCC applies by default wherever the
# target has FMA (aarch64, or x86-64 built with -march=native).
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  file(GLOB HYPOSCOPE_GEN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/gen/*.cpp)
  set_source_files_properties(${HYPOSCOPE_GEN_SOURCES} PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
endif()
