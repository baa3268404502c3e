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
