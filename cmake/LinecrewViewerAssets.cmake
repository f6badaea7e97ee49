# The replay page's sources (src/viz/viewer/) compiled into the library, as the default mission
# tree is: the page needs no install path at run time. Editing a source re-runs the configure
# step. Appends the generated file to LINECREW_SOURCES.
set(LINECREW_VIEWER_DIR ${PROJECT_SOURCE_DIR}/src/viz/viewer)
# Scripts in load order: each later file may use what the earlier ones define.
set(LINECREW_VIEWER_SCRIPTS data.js map.js gantt.js uavs.js log.js player.js main.js)

function(linecrew_read_viewer_asset file out_var)
  set(path ${LINECREW_VIEWER_DIR}/${file})
  file(READ ${path} content)
  set_property(DIRECTORY ${PROJECT_SOURCE_DIR} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${path})
  # The raw string's delimiter and the page's own element ends must not occur in a source.
  set(forbidden ")linecrew_asset\"")
  if(NOT file STREQUAL "page.html")
    list(APPEND forbidden "</script" "</style" "<!--")
  endif()
  string(TOLOWER "${content}" lower)
  foreach(text IN LISTS forbidden)
    string(FIND "${lower}" "${text}" at)
    if(NOT at EQUAL -1)
      message(FATAL_ERROR "${path} must not contain '${text}'")
    endif()
  endforeach()
  set(${out_var} "${content}" PARENT_SCOPE)
endfunction()

linecrew_read_viewer_asset(page.html LINECREW_VIEWER_TEMPLATE)
linecrew_read_viewer_asset(viewer.css LINECREW_VIEWER_STYLE)
set(LINECREW_VIEWER_SCRIPT "")
foreach(script IN LISTS LINECREW_VIEWER_SCRIPTS)
  linecrew_read_viewer_asset(${script} content)
  string(APPEND LINECREW_VIEWER_SCRIPT "// ---- ${script}\n${content}\n")
endforeach()
configure_file(${PROJECT_SOURCE_DIR}/cmake/viewer_assets.cpp.in
               ${LINECREW_GENERATED_DIR}/viewer_assets.cpp @ONLY)
list(APPEND LINECREW_SOURCES ${LINECREW_GENERATED_DIR}/viewer_assets.cpp)
