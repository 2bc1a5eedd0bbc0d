# cmake -DBUILD_DIR=... -DWORK_DIR=... -DEXAMPLE_DIR=... -DGENERATOR=...
#       -DC_COMPILER=... [-DC_FLAGS=...] -DVERSION=... -P package_test.cmake
# Installs BUILD_DIR into WORK_DIR/prefix, builds EXAMPLE_DIR against it with
# find_package(gltape) and runs it; then checks that the installed gltape
# capture preloads the installed shim. Any failure is a FATAL_ERROR.
foreach(v BUILD_DIR WORK_DIR EXAMPLE_DIR GENERATOR C_COMPILER VERSION)
  if(NOT DEFINED ${v})
    message(FATAL_ERROR "package_test: -D${v}= missing")
  endif()
endforeach()
set(prefix ${WORK_DIR}/prefix)
set(build ${WORK_DIR}/build)
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "package_test: ${what} failed (${rc}):\n${out}\n${err}")
  endif()
  message(STATUS "package_test: ${what}: ok")
  set(last_output "${out}${err}" PARENT_SCOPE)
endfunction()

run("install into ${prefix}" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
foreach(f bin/gltape lib/gltape/libgltape-capture.so include/softgl/osmesa.h include/softgl/softgl.h)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "package_test: ${prefix}/${f} not installed")
  endif()
endforeach()

# The example sees only the prefix: no package registry, no build tree.
run("configure ${EXAMPLE_DIR}" ${CMAKE_COMMAND} -S ${EXAMPLE_DIR} -B ${build} -G ${GENERATOR}
    -DCMAKE_C_COMPILER=${C_COMPILER} "-DCMAKE_C_FLAGS=${C_FLAGS}" -DCMAKE_PREFIX_PATH=${prefix}
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF
    -DCMAKE_BUILD_TYPE=RelWithDebInfo)
string(FIND "${last_output}" "gltape ${VERSION} from ${prefix}/" at)
if(at EQUAL -1)
  message(FATAL_ERROR "package_test: the example did not find gltape ${VERSION} in ${prefix}:\n${last_output}")
endif()
run("build" ${CMAKE_COMMAND} --build ${build})
run("run softgl-triangle" ${build}/softgl-triangle)
message(STATUS "${last_output}")
# it ran on the installed libsoftgl.so, not the build tree's
find_program(LDD ldd)
if(LDD)
  run("ldd softgl-triangle" ${LDD} ${build}/softgl-triangle)
  if(NOT last_output MATCHES "libsoftgl\\.so[^\n]*=> ${prefix}/")
    message(FATAL_ERROR "package_test: softgl-triangle does not load ${prefix}'s libsoftgl.so:\n${last_output}")
  endif()
endif()

# The installed CLI preloads the installed shim (cli/cmd_capture.cpp looks at
# ../lib/gltape/ from its own folder).
run("installed gltape capture" ${CMAKE_COMMAND} -E env --unset=GLTAPE_CAPTURE_LIB --unset=LD_PRELOAD
    ${prefix}/bin/gltape capture -o ${WORK_DIR}/env.gltape -- /bin/sh -c "echo LD_PRELOAD=$LD_PRELOAD")
file(REAL_PATH ${prefix}/lib/gltape/libgltape-capture.so shim)
if(NOT last_output MATCHES "LD_PRELOAD=([^\n]*:)?${shim}(:|\n)")
  message(FATAL_ERROR "package_test: the installed gltape does not preload ${shim}:\n${last_output}")
endif()
message(STATUS "package_test: passed")
