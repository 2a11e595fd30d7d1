# labs/ — one lab per folder: a GL-free model and a view that draws it (docs/architecture.md).
#
# cglab::lab_model is the GL-free half every lab model builds on (LabContext, LabModel); a lab's
# folder adds, in its own CMakeLists.txt,
#   cglab_library(mylab_model SOURCES model/my_model.cpp DEPS cglab::lab_model cglab::mylogic)
#   target_sources(cglab_labs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/my_view.cpp)
#   target_link_libraries(cglab_labs PUBLIC cglab::mylab_model)
# scripts/check-layers.sh keeps lab_context.*, lab_model.* and every LAB/model/ folder GL-free.
cglab_library(lab_model SOURCES lab_context.cpp DEPS cglab::core HEADERS lab_context.h lab_model.h)
# The UI's fonts, embedded from Debian's fonts-dejavu-core (labs/ui_fonts.h).
foreach(font DejaVuSans DejaVuSans-Bold DejaVuSansMono)
  find_file(CGLAB_FONT_${font} ${font}.ttf PATHS /usr/share/fonts/truetype/dejavu NO_DEFAULT_PATH NO_CMAKE_FIND_ROOT_PATH REQUIRED)
endforeach()
cglab_embed_files(${CMAKE_CURRENT_BINARY_DIR}/embedded_fonts.cpp embedded_font_sans=${CGLAB_FONT_DejaVuSans}
  embedded_font_sans_bold=${CGLAB_FONT_DejaVuSans-Bold} embedded_font_mono=${CGLAB_FONT_DejaVuSansMono})
cglab_library(labs SOURCES file_chooser.cpp markdown_document.cpp markdown_view.cpp matrix_stack_panel.cpp matrix_stack_trace.cpp
  model_drawing.cpp panel.cpp ui_fonts.cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_fonts.cpp
  DEPS cglab::lab_model cglab::gl PkgConfig::IMGUI PkgConfig::MD4C)
target_include_directories(cglab_labs PUBLIC ${IMGUI_INCLUDEDIR}/backends)
# Every folder here with a CMakeLists.txt is a lab (its registration line is in app/lab_registry.cpp).
file(GLOB CGLAB_LAB_LIST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/CMakeLists.txt)
foreach(list_file IN LISTS CGLAB_LAB_LIST_FILES)
  get_filename_component(folder ${list_file} DIRECTORY)
  add_subdirectory(${folder})
endforeach()
