# exactgrasp_library(NAME EXPORT_NAME): the usage requirements every exactgrasp library shares.
# NAME is the build-tree target (exactgrasp_exact, ...); consumers see exactgrasp::EXPORT_NAME,
# both after find_package(exactgrasp) and after add_subdirectory (an ALIAS). Headers live in
# FOLDER/include, installed to include/.
function(exactgrasp_library name export_name)
  get_target_property(type ${name} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")  # header-only (engine/)
    set(scope INTERFACE)
  else()
    set(scope PUBLIC)
  endif()
  target_include_directories(${name} ${scope}
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  target_compile_features(${name} ${scope} cxx_std_20)
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    target_link_libraries(${name} PRIVATE $<BUILD_INTERFACE:exactgrasp_warnings>)
  endif()
  set_target_properties(${name} PROPERTIES EXPORT_NAME ${export_name})
  add_library(exactgrasp::${export_name} ALIAS ${name})
  set_property(GLOBAL APPEND PROPERTY EXACTGRASP_LIBRARIES ${name})
endfunction()
