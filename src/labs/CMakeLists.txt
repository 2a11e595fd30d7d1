# labs/ — one lab per folder: a GL-free model and a view that draws it (docs/architecture.md).
#
# cglab::lab_model is the GL-free half every lab model builds on (LabContext, LabModel);
# cglab::labs is the code the views share (the LabView interface, the panel, the file chooser, the
# matrix-stack panel), exposing only its own headers. A lab's folder adds, in its own CMakeLists.txt,
#   cglab_library(mylab_model SOURCES model/my_model.cpp DEPS cglab::lab_model cglab::mylogic)
#   cglab_lab_view(mylab SOURCES my_view.cpp [DEPS ...])
# and its registry entry (app/lab_registry.cpp) names MyModel and MyView.
# Each view is its own target, cglab::LAB_view, that links cglab::labs, its own model and its DEPS:
# one lab including another lab's folder does not compile. cglab::lab_views links them all (for
# the app's registry). scripts/check-layers.sh checks the same, and keeps lab_context.*,
# lab_model.* and every LAB/model/ folder GL-free.
cglab_library(lab_model SOURCES lab_context.cpp DEPS cglab::core HEADERS lab_context.h lab_model.h)
# The UI's fonts, embedded from Debian's fonts-dejavu-core (labs/ui_fonts.h).
foreach(font DejaVuSans DejaVuSans-Bold DejaVuSansMono)
  find_file(CGLAB_FONT_${font} ${font}.ttf PATHS /usr/share/fonts/truetype/dejavu NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH REQUIRED)
endforeach()
cglab_embed_files(${CMAKE_CURRENT_BINARY_DIR}/embedded_fonts.cpp embedded_font_sans=${CGLAB_FONT_DejaVuSans}
  embedded_font_sans_bold=${CGLAB_FONT_DejaVuSans-Bold} embedded_font_mono=${CGLAB_FONT_DejaVuSansMono})
cglab_library(labs SOURCES file_chooser.cpp file_chooser_rules.cpp markdown_document.cpp markdown_view.cpp matrix_stack_panel.cpp matrix_stack_trace.cpp
  model_drawing.cpp panel.cpp ui_fonts.cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_fonts.cpp
  DEPS cglab::lab_model cglab::gl cglab::helicopter PkgConfig::IMGUI PkgConfig::MD4C
  HEADERS embedded_fonts.h file_chooser_rules.h lab_view.h markdown_document.h markdown_view.h matrix_stack_panel.h matrix_stack_trace.h model_drawing.h
          orbit_drag.h panel.h ui_fonts.h)
target_include_directories(cglab_labs PUBLIC ${IMGUI_INCLUDEDIR}/backends)

# cglab_lab_view(LAB SOURCES ... [DEPS ...]): the view of the lab whose folder calls it (the
# folder's files but model/), as the target cglab::LAB_view.
function(cglab_lab_view lab)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  cglab_library(${lab}_view SOURCES ${ARG_SOURCES} DEPS cglab::labs cglab::${lab}_model ${ARG_DEPS})
  set_property(GLOBAL APPEND PROPERTY CGLAB_LAB_VIEWS cglab::${lab}_view)
endfunction()
# Every folder here with a CMakeLists.txt is a lab (its registration line is in app/lab_registry.cpp).
file(GLOB CGLAB_LAB_LIST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list_file IN LISTS CGLAB_LAB_LIST_FILES)
  get_filename_component(folder ${list_file} DIRECTORY)
  add_subdirectory(${folder})
endforeach()
get_property(CGLAB_LAB_VIEW_TARGETS GLOBAL PROPERTY CGLAB_LAB_VIEWS)
add_library(cglab_lab_views INTERFACE)
add_library(cglab::lab_views ALIAS cglab_lab_views)
target_link_libraries(cglab_lab_views INTERFACE ${CGLAB_LAB_VIEW_TARGETS})
