# `vlp report`: one self-contained HTML page of a run (fixes, truth, impact
# rows), the plots drawn with cairo as inline SVG and as PNG; DejaVu Sans
# through FreeType (Debian: libcairo2-dev, fonts-dejavu-core).
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-svg cairo-png cairo-ft freetype2)

add_library(vlp_report STATIC report_data.cpp plot.cpp plots.cpp report_html.cpp)
target_include_directories(vlp_report PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vlp_report PUBLIC vlp_locate vlp_rows vlp_common PkgConfig::CAIRO)

add_library(vlp_report_command OBJECT command.cpp)
vlp_add_command(vlp_report_command)
target_link_libraries(vlp_report_command PUBLIC vlp_report)
