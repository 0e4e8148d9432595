# Each subcommand is one file Cmd<Name>.cpp defining
#   te::cli::Command te::cli::add<Name>Command(CLI::App& app);
# The list below is generated from the files present, so adding a subcommand
# touches no shared file.
file(GLOB _te_cmd_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Cmd*.cpp)
list(SORT _te_cmd_sources)
set(_te_cmd_list "")
foreach(_src IN LISTS _te_cmd_sources)
  get_filename_component(_n ${_src} NAME_WE)
  string(REGEX REPLACE "^Cmd" "" _n ${_n})
  string(APPEND _te_cmd_list "TE_COMMAND(${_n})\n")
endforeach()
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/Commands.inc CONTENT "${_te_cmd_list}")

add_subdirectory(bench)
te_add_executable(thirdeye SOURCES main.cpp ${_te_cmd_sources}
  LIBS thirdeye::thirdeye te_bench_harness CLI11::CLI11 nlohmann_json::nlohmann_json)
target_include_directories(thirdeye PRIVATE ${CMAKE_CURRENT_BINARY_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
install(TARGETS thirdeye RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
set_property(GLOBAL APPEND PROPERTY TE_INSTALLED_PROGRAMS thirdeye) # stripped on install
