# Every apps/<exe>/ folder holds a thin main.cpp and a CMakeLists.txt.
file(GLOB app_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
set(commands "")
foreach(dir IN LISTS app_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
    get_filename_component(command ${dir} NAME)
    list(APPEND commands ${command})
  endif()
endforeach()
# For the tests that cover every command.
set_property(GLOBAL PROPERTY TFSERVO_COMMANDS ${commands})

# Bash completion: one script for every command, installed once and linked
# under each command's name, the file bash-completion loads on first use.
set(completions_dir ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
install(FILES ${PROJECT_SOURCE_DIR}/share/bash-completion/completions/tfservo
  DESTINATION ${completions_dir})
foreach(command IN LISTS commands)
  install(CODE "file(CREATE_LINK tfservo
    \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${completions_dir}/${command}\" SYMBOLIC)")
endforeach()
