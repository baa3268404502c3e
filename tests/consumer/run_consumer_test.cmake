# Installs the built library into a scratch prefix, configures and builds the consumer project
# against it with find_package(msa), and runs it; then the same program as a consumer of the
# engine component alone, configured with the packages only other components need hidden
# (CMAKE_DISABLE_FIND_PACKAGE_<name>: find_package of them fails), so that it fails if the
# package config looks them up for msa::engine. Invoked by ctest (tests/CMakeLists.txt).
set(prefix ${BUILD_DIR}/consumer-test/prefix)
file(REMOVE_RECURSE ${BUILD_DIR}/consumer-test)
function(run)
  execute_process(COMMAND ${ARGV} RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "consumer test: command failed (${status}): ${ARGV}")
  endif()
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
set(hidden "")
foreach(package NLopt pagmo yaml-cpp nlohmann_json ZLIB)
  list(APPEND hidden -DCMAKE_DISABLE_FIND_PACKAGE_${package}=ON)
endforeach()
foreach(case whole engine)
  set(consumer_build ${BUILD_DIR}/consumer-test/build-${case})
  set(options "")
  if(case STREQUAL engine)
    set(options -DMSA_CONSUMER_ENGINE_ONLY=ON ${hidden})
  endif()
  run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/tests/consumer -B ${consumer_build} -G ${GENERATOR}
      -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release ${options})
  run(${CMAKE_COMMAND} --build ${consumer_build})
  run(${consumer_build}/consumer)
endforeach()

# The installed program draws with the installed Python package, not the build tree's
# (apps/python_package.cpp): a map through PREFIX/bin/msa-stiffness, its interpreter a wrapper
# (MSA_STIFFNESS_PYTHON) that records the PYTHONPATH it is given, which must be the installed
# package's folder, PREFIX/lib/python3/dist-packages (MSA_PYTHON_INSTALL_DIR's default).
if(EXISTS ${prefix}/bin/msa-stiffness AND EXISTS /usr/bin/python3)
  set(scratch ${BUILD_DIR}/consumer-test/program)
  file(MAKE_DIRECTORY ${scratch})
  file(WRITE ${scratch}/python.sh
       "#!/bin/sh\nprintf '%s' \"$PYTHONPATH\" > '${scratch}/pythonpath.txt'\n"
       "exec /usr/bin/python3 \"$@\"\n")
  file(CHMOD ${scratch}/python.sh PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
  run(${CMAKE_COMMAND} -E env MSA_STIFFNESS_PYTHON=${scratch}/python.sh
      ${prefix}/bin/msa-stiffness map ${SOURCE_DIR}/examples/wrist-rehab.yaml --grid y:-30:30:5
      --index min-rot-stiffness --out ${scratch}/map)
  file(READ ${scratch}/pythonpath.txt pythonpath)
  file(REAL_PATH ${prefix}/lib/python3/dist-packages expected)
  if(NOT EXISTS ${pythonpath}/msa_stiffness/plot.py OR NOT pythonpath STREQUAL expected)
    message(FATAL_ERROR "consumer test: the installed program ran the Python package in "
                        "'${pythonpath}', expected the installed one, '${expected}'")
  endif()
  file(READ ${scratch}/map.png magic LIMIT 8 HEX)
  if(NOT magic STREQUAL "89504e470d0a1a0a")
    message(FATAL_ERROR "consumer test: the installed program's map.png is not a PNG (${magic})")
  endif()
endif()
