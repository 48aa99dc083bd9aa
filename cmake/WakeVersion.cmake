# Records the code version (git describe) and the build flags, so every output file can name
# the exact code that wrote it. Re-run at every build through a custom target.
set(WAKE_VERSION_IN ${CMAKE_CURRENT_LIST_DIR}/build_info.h.in)
set(WAKE_VERSION_OUT ${CMAKE_BINARY_DIR}/generated/wake/build_info.h)
string(TOUPPER "${CMAKE_BUILD_TYPE}" _wake_bt)
set(WAKE_BUILD_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_wake_bt}}")
if(WAKE_NATIVE)
  string(APPEND WAKE_BUILD_FLAGS " -march=native")
endif()
add_custom_target(wake_build_info
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DIN=${WAKE_VERSION_IN} -DOUT=${WAKE_VERSION_OUT}
          -DFLAGS=${WAKE_BUILD_FLAGS} -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
          -DCOMPILER=${CMAKE_CXX_COMPILER_ID}-${CMAKE_CXX_COMPILER_VERSION}
          -P ${CMAKE_CURRENT_LIST_DIR}/WakeWriteVersion.cmake
  BYPRODUCTS ${WAKE_VERSION_OUT}
  COMMENT "Recording code version")
