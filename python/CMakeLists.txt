# The Python package `ancf` (python/ancf, docs/python.md), with
# -DANCF_PYTHON=ON: `cmake --install` copies it into Debian's site
# directory under the prefix (<prefix>/lib/python3.X/dist-packages/ancf,
# on Debian python3's sys.path for the prefixes /usr/local and /usr) and writes
# ancf/_config.py with the installed libancf.so's path, so that `import
# ancf` needs no ANCF_LIBRARY. Pure Python (cffi ABI mode): nothing is
# compiled here. Its install rules are the component `python`
# (`cmake --install build --component python` installs only the package).

# Debian's interpreter, the one with python3-cffi and python3-numpy (a
# python3 earlier on PATH, e.g. pyenv's, may have neither)
set(ANCF_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
    "Python interpreter of the ancf package (Debian's, with cffi and numpy)")
# Debian's python3 looks in <prefix>/lib/python3.X/dist-packages for the
# prefixes /usr/local and /usr (its sys.path; the unversioned
# /usr/local/lib/python3/dist-packages is not on it)
execute_process(COMMAND ${ANCF_PYTHON_EXECUTABLE} -c
                "import sys; print('lib/python%d.%d/dist-packages' % sys.version_info[:2])"
                OUTPUT_VARIABLE _ancf_python_site OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE _ancf_python_site_rc)
if(NOT _ancf_python_site_rc EQUAL 0)
  set(_ancf_python_site lib/python3/dist-packages)
endif()
set(ANCF_PYTHON_INSTALL_DIR ${_ancf_python_site} CACHE PATH
    "where the ancf package goes, relative to the install prefix (Debian layout)")
include(GNUInstallDirs)

# the shared library the package loads (cffi dlopen needs a shared one;
# ancf_static is the static twin)
set(ANCF_PYTHON_LIBRARY_TARGET ancf)
get_target_property(_ancf_python_type ${ANCF_PYTHON_LIBRARY_TARGET} TYPE)
if(_ancf_python_type STREQUAL "SHARED_LIBRARY")
  # libancf.so.0, the name that survives a patch release's reinstall
  set(_ancf_python_file "$<TARGET_SONAME_FILE_NAME:${ANCF_PYTHON_LIBRARY_TARGET}>")
else()
  message(WARNING "ANCF_PYTHON: the library target '${ANCF_PYTHON_LIBRARY_TARGET}' "
          "is ${_ancf_python_type}; the Python package loads a shared libancf.so")
  set(_ancf_python_file "$<TARGET_FILE_NAME:${ANCF_PYTHON_LIBRARY_TARGET}>")
endif()

execute_process(COMMAND ${ANCF_PYTHON_EXECUTABLE} -c "import cffi, numpy"
                RESULT_VARIABLE _ancf_python_modules OUTPUT_QUIET ERROR_QUIET)
if(NOT _ancf_python_modules EQUAL 0)
  message(WARNING "ANCF_PYTHON: ${ANCF_PYTHON_EXECUTABLE} cannot import cffi "
          "and numpy; the package installs but needs them at run time "
          "(tools/install-deps.sh installs python3-cffi python3-numpy)")
endif()

install(DIRECTORY ancf DESTINATION ${ANCF_PYTHON_INSTALL_DIR} COMPONENT python
        FILES_MATCHING PATTERN "*.py"
        PATTERN "_config.py" EXCLUDE
        PATTERN "__pycache__" EXCLUDE)

# _config.py at install time, so that `cmake --install --prefix P` and
# DESTDIR give the right path: the library's place in the final tree
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(_ancf_python_libdir "${CMAKE_INSTALL_LIBDIR}")
else()
  set(_ancf_python_libdir "\${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_LIBDIR}")
endif()
install(CODE "
  set(_library \"${_ancf_python_libdir}/${_ancf_python_file}\")
  set(_config \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${ANCF_PYTHON_INSTALL_DIR}/ancf/_config.py\")
  message(STATUS \"Installing: \${_config} (library \${_library})\")
  file(WRITE \"\${_config}\"
       \"\\\"\\\"\\\"Written by cmake --install (ANCF_PYTHON): the installed libancf.\\\"\\\"\\\"\\nLIBRARY = '\${_library}'\\n\")
  list(APPEND CMAKE_INSTALL_MANIFEST_FILES \"\${_config}\")
" COMPONENT python)
