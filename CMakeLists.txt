# CMake build of the lux core, for firmware projects that build with CMake (Raspberry Pi Pico SDK,
# ESP-IDF, Zephyr ...). The Makefile stays the primary build; this file only builds the library:
#
#   add_subdirectory(lux)                  # this directory
#   target_link_libraries(app PRIVATE lux)
#
# Options (cache variables; set them before add_subdirectory or with -D):
#   LUX_NO_FLOAT   ON: the fixed-point pipeline only, no float code and no float entry points
#                  (defined for lux and for everything that links it, as lux.h needs it too)
#   LUX_DEFINES    extra preprocessor definitions for lux and its users, ;-separated
#                  (e.g. "LUX_SOMETHING=4;LUX_OTHER"), passed through unchanged
#   LUX_LINK_LIBM  link the C maths library (float builds only; default ON)
# Cross builds: embedded/arm-none-eabi.cmake is a toolchain file for Arm Cortex-M
# (cmake -DCMAKE_TOOLCHAIN_FILE=embedded/arm-none-eabi.cmake -DCMAKE_BUILD_TYPE=MinSizeRel ...).
cmake_minimum_required(VERSION 3.13)

file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/include/lux/lux.h" _lux_version_line
     REGEX "^#define LUX_VERSION \"[0-9.]+\"")
string(REGEX REPLACE ".*\"([0-9.]+)\".*" "\\1" _lux_version "${_lux_version_line}")
project(lux VERSION ${_lux_version} DESCRIPTION "OpenGL 1.x fixed-function lighting pipeline in float and fixed point" LANGUAGES C)

option(LUX_NO_FLOAT "Build only the fixed-point pipeline (no float code or entry points)" OFF)
set(LUX_DEFINES "" CACHE STRING "Extra preprocessor definitions for lux and its users (;-separated)")
option(LUX_LINK_LIBM "Link the C maths library (float builds only)" ON)

file(GLOB LUX_SOURCES CONFIGURE_DEPENDS
     "${CMAKE_CURRENT_LIST_DIR}/lib/*.c" "${CMAKE_CURRENT_LIST_DIR}/lib/*/*.c")
if(NOT LUX_SOURCES)
  message(FATAL_ERROR "lux: no sources found under ${CMAKE_CURRENT_LIST_DIR}/lib")
endif()

add_library(lux STATIC ${LUX_SOURCES})
add_library(lux::lux ALIAS lux)
target_include_directories(lux
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_LIST_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_LIST_DIR}/lib)
set_target_properties(lux PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)

if(LUX_NO_FLOAT)
  target_compile_definitions(lux PUBLIC LUX_NO_FLOAT)
elseif(LUX_LINK_LIBM)
  target_link_libraries(lux PUBLIC m)
endif()
if(LUX_DEFINES)
  target_compile_definitions(lux PUBLIC ${LUX_DEFINES})
endif()

if(CMAKE_C_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(lux PRIVATE -Wall -Wextra)
  # as the Makefile's LUX_FP_FLAGS: lets the float pipeline's lanes vectorise, changes no result
  set_source_files_properties(${CMAKE_CURRENT_LIST_DIR}/lib/pipe_float.c PROPERTIES
    COMPILE_OPTIONS "-fno-math-errno;-fno-trapping-math")
  if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
    # Bare metal: one section per function and object (so --gc-sections keeps only what is used),
    # and no libc calls invented from loops.
    target_compile_options(lux PRIVATE -ffunction-sections -fdata-sections -ffreestanding)
    if(CMAKE_C_COMPILER_ID STREQUAL "GNU")
      target_compile_options(lux PRIVATE -fno-tree-loop-distribute-patterns)
    endif()
  endif()
endif()

install(TARGETS lux ARCHIVE DESTINATION lib)
install(DIRECTORY "${CMAKE_CURRENT_LIST_DIR}/include/lux" DESTINATION include)
