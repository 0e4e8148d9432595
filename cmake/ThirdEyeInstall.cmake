# `make install` / `cmake --install`: the libraries, headers, CMake package
# (with components), thirdeye.pc, and under share/thirdeye/ the demo
# configurations and sources.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

get_property(_te_mods GLOBAL PROPERTY TE_MODULES)
install(TARGETS ${_te_mods} te_thirdeye EXPORT ThirdEyeTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/thirdeye DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/thirdeye/core/Version.hpp
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/thirdeye/core)
install(EXPORT ThirdEyeTargets NAMESPACE thirdeye:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ThirdEye)

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ThirdEyeConfig.cmake.in
  ${PROJECT_BINARY_DIR}/ThirdEyeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ThirdEye)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/ThirdEyeConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/ThirdEyeConfig.cmake ${PROJECT_BINARY_DIR}/ThirdEyeConfigVersion.cmake
  ${PROJECT_BINARY_DIR}/ThirdEyeComponents.cmake ${PROJECT_SOURCE_DIR}/cmake/ThirdEyeDependencies.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/ThirdEye)

# thirdeye.pc: every module, a module before those it uses; what they link
# privately goes to the .private fields (used by `pkg-config --static`).
get_property(_te_order GLOBAL PROPERTY TE_MODULE_LINK_ORDER)
set(_te_pc_libs "")
set(_te_pc_private "")
foreach(_n IN LISTS _te_order)
  string(APPEND _te_pc_libs " -lthirdeye_${_n}")
  get_property(_f GLOBAL PROPERTY TE_MODULE_FINDS_${_n})
  list(APPEND _te_pc_private ${_f})
endforeach()
list(REMOVE_DUPLICATES _te_pc_private)
set(_te_pc_requires_private "")
set(_te_pc_libs_private "")
foreach(_d IN LISTS _te_pc_private)
  if(_d STREQUAL "Threads")
    string(APPEND _te_pc_libs_private " -pthread")
  elseif(DEFINED _te_pkg_${_d})
    list(APPEND _te_pc_requires_private ${_te_pkg_${_d}})
  elseif(_d MATCHES "^(glfw3|tinyobjloader)$")
    list(APPEND _te_pc_requires_private ${_d})
  elseif(_d STREQUAL "TinyGLTF")
    list(APPEND _te_pc_requires_private tinygltf)
  endif() # OpenCV and glm are public (Requires); CLI11, nlohmann_json: headers only
endforeach()
foreach(_l IN LISTS CMAKE_DL_LIBS)
  string(APPEND _te_pc_libs_private " -l${_l}")
endforeach()
list(JOIN _te_pc_requires_private ", " _te_pc_requires_private)
# Relocatable: the prefix is where the file lies (pkg-config's pcfiledir).
file(RELATIVE_PATH _te_pc_up /p/${CMAKE_INSTALL_LIBDIR}/pkgconfig /p)
string(REGEX REPLACE "/$" "" _te_pc_up "${_te_pc_up}")
file(WRITE ${PROJECT_BINARY_DIR}/thirdeye.pc
"prefix=\${pcfiledir}/${_te_pc_up}
libdir=\${prefix}/${CMAKE_INSTALL_LIBDIR}
includedir=\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}

Name: ThirdEye
Description: Augmented-reality research framework: input, marker tracking, AR rendering, sinks
Version: ${PROJECT_VERSION}
Requires: opencv4 >= 4.6, glm
Requires.private: ${_te_pc_requires_private}
Cflags: -std=c++20 -I\${includedir}
Libs: -L\${libdir}${_te_pc_libs}
Libs.private:${_te_pc_libs_private}
")
install(FILES ${PROJECT_BINARY_DIR}/thirdeye.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# What the demos need beside the binary: their configurations (thirdeye run
# finds `model` as share/thirdeye/configs/model.plf) and their sources, to
# read and copy.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/thirdeye/configs
  FILES_MATCHING PATTERN "*.plf")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/apps/demos/ DESTINATION ${CMAKE_INSTALL_DATADIR}/thirdeye/demos
  FILES_MATCHING PATTERN "*.cpp" PATTERN "*.hpp" PATTERN "CMakeLists.txt")

# A release install carries no debug information (the RelWithDebInfo build
# tree keeps it for debugging): every installed library and program is
# stripped of it unless THIRDEYE_INSTALL_DEBUG_INFO is ON.
option(THIRDEYE_INSTALL_DEBUG_INFO "Keep debug information in installed libraries and programs" OFF)
if(NOT THIRDEYE_INSTALL_DEBUG_INFO AND CMAKE_STRIP)
  set(_te_strip "")
  foreach(_m IN LISTS _te_mods)
    list(APPEND _te_strip "${CMAKE_INSTALL_LIBDIR}/$<TARGET_FILE_NAME:${_m}>")
  endforeach()
  get_property(_te_programs GLOBAL PROPERTY TE_INSTALLED_PROGRAMS)
  foreach(_p IN LISTS _te_programs)
    list(APPEND _te_strip "${CMAKE_INSTALL_BINDIR}/$<TARGET_FILE_NAME:${_p}>")
  endforeach()
  install(CODE "
    foreach(_f ${_te_strip})
      set(_path \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/\${_f}\")
      if(EXISTS \"\${_path}\")
        execute_process(COMMAND \"${CMAKE_STRIP}\" --strip-debug \"\${_path}\" RESULT_VARIABLE _rc)
        if(NOT _rc EQUAL 0)
          message(FATAL_ERROR \"strip --strip-debug \${_path} failed\")
        endif()
      endif()
    endforeach()
  ")
endif()
