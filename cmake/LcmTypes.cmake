# Generates C++ headers and a Java jar from every lcmtypes/marblebot_<type>.lcm.
# The glob is CONFIGURE_DEPENDS, so a new .lcm file needs no CMake edit; each output
# depends on its .lcm file, so a changed one regenerates. Each C++ header is then hardened
# against hostile length fields (cmake/LcmHarden.cmake).
function(marblebot_lcmtypes)
  file(GLOB lcm_files CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/lcmtypes/marblebot_*.lcm)
  set(cpp_dir ${CMAKE_BINARY_DIR}/lcmtypes/cpp)
  set(java_dir ${CMAKE_BINARY_DIR}/lcmtypes/java)
  set(class_dir ${CMAKE_BINARY_DIR}/lcmtypes/classes)
  set(hpp_files)
  set(java_files)
  foreach(lcm_file ${lcm_files})
    get_filename_component(stem ${lcm_file} NAME_WE)
    string(REGEX REPLACE "^marblebot_" "" type ${stem})
    set(hpp ${cpp_dir}/marblebot/${type}.hpp)
    set(java ${java_dir}/marblebot/${type}.java)
    add_custom_command(
      OUTPUT ${hpp} ${java}
      COMMAND ${LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath ${cpp_dir}
              --java --jpath ${java_dir} ${lcm_file}
      COMMAND ${CMAKE_COMMAND} -DFILE=${hpp} -P ${CMAKE_SOURCE_DIR}/cmake/LcmHarden.cmake
      DEPENDS ${lcm_file} ${CMAKE_SOURCE_DIR}/cmake/LcmHarden.cmake
      COMMENT "lcm-gen ${stem}.lcm"
      VERBATIM)
    list(APPEND hpp_files ${hpp})
    list(APPEND java_files ${java})
  endforeach()

  set(jar ${CMAKE_BINARY_DIR}/lcmtypes/marblebot_lcmtypes.jar)
  add_custom_command(
    OUTPUT ${jar}
    COMMAND ${CMAKE_COMMAND} -E rm -rf ${class_dir}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${class_dir}
    COMMAND ${Java_JAVAC_EXECUTABLE} -nowarn -cp ${LCM_JAR} -d ${class_dir} ${java_files}
    COMMAND ${Java_JAR_EXECUTABLE} cf ${jar} -C ${class_dir} .
    DEPENDS ${java_files}
    COMMENT "javac + jar marblebot_lcmtypes.jar"
    VERBATIM)

  add_custom_target(marblebot_lcmtypes_gen ALL DEPENDS ${hpp_files} ${jar})
  add_library(marblebot_lcmtypes INTERFACE)
  add_dependencies(marblebot_lcmtypes marblebot_lcmtypes_gen)
  # SYSTEM: generated code is not ours to warn about.
  target_include_directories(marblebot_lcmtypes SYSTEM INTERFACE ${cpp_dir})
  target_link_libraries(marblebot_lcmtypes INTERFACE PkgConfig::LCM)
  # LCM 1.3.1's lcm_coretypes.h encodes and decodes doubles through int64_t pointers, a
  # strict-aliasing violation: at -O2 GCC then keeps a value-initialised field's 0 after
  # decode (seen: pose2d_t p{}; p.decode(...) left p.x == 0). Every user of the types
  # compiles without that assumption.
  target_compile_options(marblebot_lcmtypes INTERFACE -fno-strict-aliasing)
  add_library(marblebot::lcmtypes ALIAS marblebot_lcmtypes)
endfunction()
