# rs_util_install_python(PROGRAMS <scripts...> DESTINATION <folder>)
#
# catkin_install_python (the devel space's wrapper and the installed copy), and the installed
# copy's first line names the interpreter of this build, #!${PYTHON_EXECUTABLE} (the
# workspace's .venv, which alone has pybullet and pocketsphinx), as the devel space's wrapper
# does. catkin keeps a shebang such as #!/usr/bin/python3 as it is, so that an installed node
# would run on Debian's interpreter without the .venv's modules.
function(rs_util_install_python)
  cmake_parse_arguments(ARG "" "DESTINATION" "PROGRAMS" ${ARGN})
  if(NOT ARG_PROGRAMS OR NOT ARG_DESTINATION OR ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "rs_util_install_python(PROGRAMS <scripts...> DESTINATION <folder>)")
  endif()
  catkin_install_python(PROGRAMS ${ARG_PROGRAMS} DESTINATION ${ARG_DESTINATION})
  foreach(program IN LISTS ARG_PROGRAMS)
    get_filename_component(name "${program}" NAME)
    set(installed "${ARG_DESTINATION}/${name}")
    # Runs at install time, after the copy above: only @...@ is filled in now.
    string(CONFIGURE [==[
      set(program "$ENV{DESTDIR}${CMAKE_INSTALL_PREFIX}/@installed@")
      file(READ "${program}" text)
      string(REGEX REPLACE "^#![^\n]*" "#!@PYTHON_EXECUTABLE@" text "${text}")
      file(WRITE "${program}" "${text}")
    ]==] code @ONLY)
    install(CODE "${code}")
  endforeach()
endfunction()
