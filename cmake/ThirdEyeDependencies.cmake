# Every external dependency, found one way, by name. The build finds them all
# (REQUIRED); the installed ThirdEyeConfig.cmake includes this same file and
# finds only those of the components a consumer asks for (QUIET, reporting
# what is missing itself), so a program that only tracks needs no GLFW, ImGui
# or cairo.

# pkg-config modules behind the PkgConfig::<name> targets.
set(_te_pkg_apriltag apriltag)
set(_te_pkg_epoxy epoxy)
set(_te_pkg_egl egl)
set(_te_pkg_cairo cairo cairo-pdf cairo-svg cairo-png)
set(_te_pkg_imgui imgui)

# te_find_dependency(<name> REQUIRED|QUIET): sets TE_DEP_FOUND.
macro(te_find_dependency _te_name _te_mode)
  if("${_te_name}" STREQUAL "OpenCV")
    find_package(OpenCV 4.6 ${_te_mode} COMPONENTS core imgproc imgcodecs videoio calib3d aruco)
    set(TE_DEP_FOUND ${OpenCV_FOUND})
  elseif(DEFINED _te_pkg_${_te_name})
    find_package(PkgConfig ${_te_mode})
    if(PKG_CONFIG_FOUND)
      pkg_check_modules(${_te_name} ${_te_mode} IMPORTED_TARGET ${_te_pkg_${_te_name}})
    endif()
    set(TE_DEP_FOUND ${${_te_name}_FOUND})
  elseif("${_te_name}" STREQUAL "glfw3")
    find_package(glfw3 3.3 ${_te_mode})
    set(TE_DEP_FOUND ${glfw3_FOUND})
  elseif("${_te_name}" STREQUAL "nlohmann_json")
    find_package(nlohmann_json 3 ${_te_mode})
    set(TE_DEP_FOUND ${nlohmann_json_FOUND})
  else()
    find_package(${_te_name} ${_te_mode})
    set(TE_DEP_FOUND ${${_te_name}_FOUND})
  endif()
endmacro()

# The dependency a link item of a module stands for ("" for none).
function(te_dependency_of item out)
  set(dep "")
  if(item MATCHES "^opencv_")
    set(dep OpenCV)
  elseif(item MATCHES "^PkgConfig::(.+)$")
    set(dep ${CMAKE_MATCH_1})
  elseif(item STREQUAL "glfw")
    set(dep glfw3)
  elseif(item MATCHES "^(glm|Threads|CLI11|nlohmann_json|tinyobjloader|TinyGLTF)::")
    set(dep ${CMAKE_MATCH_1})
  endif()
  set(${out} "${dep}" PARENT_SCOPE)
endfunction()

# What the modules link that the browser build has not: OpenCV's videoio,
# libepoxy (WebGL2 comes from <GLES3/gl3.h>), cairo, EGL and GLFW.
if(EMSCRIPTEN)
  set(TE_OPENCV_VIDEOIO "")
  set(TE_EPOXY "")
else()
  set(TE_OPENCV_VIDEOIO opencv_videoio)
  set(TE_EPOXY PkgConfig::epoxy)
endif()

if(EMSCRIPTEN AND NOT _te_finding_for_consumer)
  include(ThirdEyeWeb)
elseif(NOT _te_finding_for_consumer)
  foreach(_te_dep Threads OpenCV glm nlohmann_json CLI11 apriltag epoxy egl cairo imgui glfw3
                  tinyobjloader TinyGLTF)
    te_find_dependency(${_te_dep} REQUIRED)
  endforeach()
endif()
