# te_add_module(<name> SOURCES ... [PUBLIC_LIBS ...] [PRIVATE_LIBS ...])
# Creates the static library te_<name>, aliased thirdeye::<name>, exported as
# thirdeye::<name> by `make install`.
function(te_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(THIRDEYE_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

function(te_add_module name)
  cmake_parse_arguments(M "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(te_${name} STATIC ${M_SOURCES})
  add_library(thirdeye::${name} ALIAS te_${name})
  set_target_properties(te_${name} PROPERTIES EXPORT_NAME ${name} OUTPUT_NAME thirdeye_${name})
  target_include_directories(te_${name}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(te_${name} PUBLIC ${M_PUBLIC_LIBS} PRIVATE ${M_PRIVATE_LIBS})
  te_set_warnings(te_${name})
  set_property(GLOBAL APPEND PROPERTY TE_MODULES te_${name})
endfunction()

# te_add_executable(<name> SOURCES ... LIBS ...): an application or tool.
function(te_add_executable name)
  cmake_parse_arguments(E "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${E_SOURCES})
  target_link_libraries(${name} PRIVATE ${E_LIBS})
  te_set_warnings(${name})
endfunction()

function(te_finish_modules)
  get_property(mods GLOBAL PROPERTY TE_MODULES)
  add_library(te_thirdeye INTERFACE)
  add_library(thirdeye::thirdeye ALIAS te_thirdeye)
  set_target_properties(te_thirdeye PROPERTIES EXPORT_NAME thirdeye)
  target_link_libraries(te_thirdeye INTERFACE ${mods})
endfunction()
