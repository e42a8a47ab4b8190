# Installs the build into a fresh prefix under the build tree, then uses
# only what was installed: the program finds its data under the prefix, a
# separate CMake project (examples/) finds the package with find_package,
# builds the C host and runs it, the same host builds with pkg-config, and a
# C++ host builds against the package's C++ libraries.
# Run by ctest (tests/CMakeLists.txt) as
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DVERSION=... -DGENERATOR=...
#         -DC_COMPILER=... -DCXX_COMPILER=... -DSANITIZE=ON|OFF -DBINDIR=... -DLIBDIR=... -DINCLUDEDIR=... -DDATADIR=...
#         -P install_test.cmake
# (the last four: the build's CMAKE_INSTALL_* folders).
cmake_minimum_required(VERSION 3.25)

# Runs a command; fails the test with its output unless it exits 0.
# OUTPUT_VARIABLE `out` receives stdout.
function(run out)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE stdout ERROR_VARIABLE stderr)
  if(NOT code EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "failed (${code}): ${command}\n${stdout}\n${stderr}")
  endif()
  set(${out} "${stdout}" PARENT_SCOPE)
endfunction()

function(expect_contains text part what)
  string(FIND "${text}" "${part}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${what}: expected '${part}' in:\n${text}")
  endif()
endfunction()

set(prefix "${WORK_DIR}/prefix")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
# Nothing may point back at the source or build tree.
set(clean_env ${CMAKE_COMMAND} -E env --unset=BROWNOUT_SHADER_DIR --unset=BROWNOUT_ASSET_DIR --unset=PKG_CONFIG_PATH)

# 1. The install, and what it must hold.
run(ignored ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${prefix}")
foreach(dir BINDIR LIBDIR INCLUDEDIR DATADIR)
  set(CMAKE_INSTALL_${dir} "${${dir}}")
endforeach()
foreach(file
    ${CMAKE_INSTALL_BINDIR}/brownout
    ${CMAKE_INSTALL_INCLUDEDIR}/brownout.h
    ${CMAKE_INSTALL_INCLUDEDIR}/brownout_version.h
    ${CMAKE_INSTALL_INCLUDEDIR}/brownout/physics/simulation.h
    ${CMAKE_INSTALL_INCLUDEDIR}/brownout/render/frame_renderer.h
    ${CMAKE_INSTALL_LIBDIR}/libbrownout.so
    ${CMAKE_INSTALL_LIBDIR}/libbrownout.so.${VERSION}
    ${CMAKE_INSTALL_LIBDIR}/libbrownout_physics.a
    ${CMAKE_INSTALL_LIBDIR}/libbrownout_render.a
    ${CMAKE_INSTALL_LIBDIR}/cmake/brownout/brownoutConfig.cmake
    ${CMAKE_INSTALL_LIBDIR}/cmake/brownout/brownoutConfigVersion.cmake
    ${CMAKE_INSTALL_LIBDIR}/pkgconfig/brownout.pc
    ${CMAKE_INSTALL_DATADIR}/brownout/shaders/dust.frag
    ${CMAKE_INSTALL_DATADIR}/brownout/assets/aircraft/uh60m.yaml
    ${CMAKE_INSTALL_DATADIR}/brownout/scenes/demo.yaml)
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "the install has no ${file}")
  endif()
endforeach()

# The library exports the C API and nothing else (capi/brownout.map).
find_program(NM nm REQUIRED)
run(symbols ${NM} -D --defined-only "${prefix}/${CMAKE_INSTALL_LIBDIR}/libbrownout.so")
string(REGEX MATCHALL "[^\n]+" symbols "${symbols}")
foreach(line IN LISTS symbols)
  if(NOT line MATCHES " brownout_[a-z_]+$")
    message(FATAL_ERROR "libbrownout.so exports more than the C API: ${line}")
  endif()
endforeach()

# 2. The installed program reads its data from the prefix and renders a
# frame of an installed scene with it.
set(data "${prefix}/${CMAKE_INSTALL_DATADIR}/brownout")
run(version ${clean_env} "${prefix}/${CMAKE_INSTALL_BINDIR}/brownout" --version)
expect_contains("${version}" "brownout ${VERSION}\n" "brownout --version")
expect_contains("${version}" "shaders: ${data}/shaders\n" "brownout --version")
expect_contains("${version}" "assets: ${data}/assets\n" "brownout --version")
run(ignored ${clean_env} "${prefix}/${CMAKE_INSTALL_BINDIR}/brownout" render "${data}/scenes/demo.yaml"
    --out "${WORK_DIR}/render" --frames 0:1 --width 64 --height 36 --quiet)
if(NOT EXISTS "${WORK_DIR}/render/frame_000000.png")
  message(FATAL_ERROR "the installed program rendered no frame_000000.png")
endif()

# 3. A separate project finds the installed package (and nothing else) and
# builds the C host; under the sanitizers the host is instrumented too, as
# the library it loads is.
set(flags "")
if(SANITIZE)
  set(flags "-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined")
endif()
run(ignored ${clean_env} ${CMAKE_COMMAND} -S "${SOURCE_DIR}/examples" -B "${WORK_DIR}/host-build" -G "${GENERATOR}"
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_C_COMPILER=${C_COMPILER} "-DCMAKE_C_FLAGS=${flags}"
    "-DCMAKE_EXE_LINKER_FLAGS=${flags}" "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
file(STRINGS "${WORK_DIR}/host-build/CMakeCache.txt" found REGEX "^brownout_DIR:")
if(NOT found STREQUAL "brownout_DIR:PATH=${prefix}/${CMAKE_INSTALL_LIBDIR}/cmake/brownout")
  message(FATAL_ERROR "find_package(brownout) found ${found}, not the installed package under ${prefix}")
endif()
run(ignored ${CMAKE_COMMAND} --build "${WORK_DIR}/host-build")

# 4. The host flies a second of hover through the library, reads the
# clusters and renders a frame into its own buffer.
run(host ${clean_env} "${WORK_DIR}/host-build/host" --seconds 1 --frame "${WORK_DIR}/frame.ppm" --size 96 54)
message(STATUS "host:\n${host}")
expect_contains("${host}" "brownout ${VERSION} (header ${VERSION}), data in ${data}\n" "host")
string(REGEX MATCH "read ([0-9]+) clusters" read "${host}")
if(NOT CMAKE_MATCH_1 GREATER 0)
  message(FATAL_ERROR "the host read no clusters after a second of hover:\n${host}")
endif()
file(SIZE "${WORK_DIR}/frame.ppm" size)
string(LENGTH "P6\n96 54\n255\n" header)
math(EXPR expected "${header} + 96 * 54 * 3")
if(NOT size EQUAL expected)
  message(FATAL_ERROR "frame.ppm has ${size} bytes, not ${expected}")
endif()

# 5. The same host through pkg-config (brownout.pc), linked with the
# installed library's path, reporting the version it was built against.
find_program(PKG_CONFIG pkg-config REQUIRED)
set(ENV{PKG_CONFIG_PATH} "${prefix}/${CMAKE_INSTALL_LIBDIR}/pkgconfig")
run(modversion ${PKG_CONFIG} --modversion brownout)
expect_contains("${modversion}" "${VERSION}" "pkg-config --modversion brownout")
run(pc_flags ${PKG_CONFIG} --cflags --libs brownout)
separate_arguments(pc_flags UNIX_COMMAND "${pc_flags}")
separate_arguments(flag_list UNIX_COMMAND "${flags}")
run(ignored ${C_COMPILER} -std=c99 -Wall -Werror ${flag_list} "${SOURCE_DIR}/examples/host.c" -o "${WORK_DIR}/host-pc"
    ${pc_flags} "-Wl,-rpath,${prefix}/${CMAKE_INSTALL_LIBDIR}" -lm)
run(host_pc ${clean_env} "${WORK_DIR}/host-pc" --seconds 0)
expect_contains("${host_pc}" "brownout ${VERSION} (header ${VERSION})" "host built with pkg-config")

# 6. A C++ host of brownout::render and brownout::physics: the exported
# include paths and link dependencies (Eigen, assimp, OSMesa, EGL) work, and
# the installed shaders draw the exact transmittance.
run(ignored ${clean_env} ${CMAKE_COMMAND} -S "${SOURCE_DIR}/tests/install/cxx_host" -B "${WORK_DIR}/cxx-build"
    -G "${GENERATOR}" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX_COMPILER} "-DCMAKE_CXX_FLAGS=${flags}"
    "-DCMAKE_EXE_LINKER_FLAGS=${flags}" "-DCMAKE_PREFIX_PATH=${prefix}" -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF)
run(ignored ${CMAKE_COMMAND} --build "${WORK_DIR}/cxx-build")
run(cxx_host ${clean_env} "${WORK_DIR}/cxx-build/cxx_host" "${data}/shaders")
message(STATUS "cxx_host: ${cxx_host}")
