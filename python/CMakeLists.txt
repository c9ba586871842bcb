# python/: the Python module `exactgrasp` (pybind11): the package python/exactgrasp/ and its C++
# core exactgrasp._core, built into build/python/exactgrasp/ (PYTHONPATH=build/python) and
# installed where the interpreter finds it (docs/python.md).
#
# The interpreter is Debian's /usr/bin/python3 unless -DPython3_EXECUTABLE says otherwise: another
# python3 may come first on PATH without numpy.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter of the exactgrasp module")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)

set(EXACTGRASP_PYTHON_DIR ${PROJECT_BINARY_DIR}/python CACHE INTERNAL "")
pybind11_add_module(exactgrasp_python src/module.cpp)
target_link_libraries(exactgrasp_python PRIVATE exactgrasp_api exactgrasp_warnings)
set_target_properties(exactgrasp_python PROPERTIES OUTPUT_NAME _core
                      LIBRARY_OUTPUT_DIRECTORY ${EXACTGRASP_PYTHON_DIR}/exactgrasp)
# pybind11's and Python's headers are not -Wshadow/-Wconversion clean: system headers.
target_include_directories(exactgrasp_python SYSTEM PRIVATE ${pybind11_INCLUDE_DIRS} ${Python3_INCLUDE_DIRS})
configure_file(exactgrasp/__init__.py ${EXACTGRASP_PYTHON_DIR}/exactgrasp/__init__.py COPYONLY)
# exactgrasp.suite and its pytest plugin (docs/suite.md); in the build tree the suite is the source
# tree's (_source_suite.py, not installed: an installed module finds share/exactgrasp/suite).
foreach(f suite.py pytest_plugin.py)
  configure_file(exactgrasp/${f} ${EXACTGRASP_PYTHON_DIR}/exactgrasp/${f} COPYONLY)
endforeach()
file(WRITE ${EXACTGRASP_PYTHON_DIR}/exactgrasp/_source_suite.py
     "# Written by python/CMakeLists.txt: the suite of the source tree this build came from.\nSUITE_DIR = \"${PROJECT_SOURCE_DIR}/suite\"\n")

# Install beside the interpreter's own site packages, relative to the prefix: with the default
# prefix /usr/local that is /usr/local/lib/python3.X/dist-packages on Debian, on python3's path.
if(NOT DEFINED EXACTGRASP_PYTHON_INSTALL_DIR)
  # Debian's python3 reads PREFIX/lib/python3.X/dist-packages for PREFIX = /usr/local; elsewhere
  # the standard posix_prefix layout (PREFIX/lib/python3.X/site-packages).
  execute_process(COMMAND ${Python3_EXECUTABLE} -c [=[
import sys, sysconfig
v = "%d.%d" % sys.version_info[:2]
if "deb_system" in sysconfig.get_scheme_names():
    print("lib/python%s/dist-packages" % v)
else:
    print(sysconfig.get_path("platlib", "posix_prefix", vars={"base": "", "platbase": ""}).lstrip("/"))
]=]
    OUTPUT_VARIABLE _eg_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
  set(EXACTGRASP_PYTHON_INSTALL_DIR ${_eg_platlib} CACHE PATH
      "Where `cmake --install` puts the Python package, relative to the prefix")
endif()
if(EXACTGRASP_INSTALL)
  install(TARGETS exactgrasp_python LIBRARY DESTINATION ${EXACTGRASP_PYTHON_INSTALL_DIR}/exactgrasp)
  install(FILES exactgrasp/__init__.py exactgrasp/suite.py exactgrasp/pytest_plugin.py
          DESTINATION ${EXACTGRASP_PYTHON_INSTALL_DIR}/exactgrasp)
endif()
