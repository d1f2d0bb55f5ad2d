# The impact row (one window and emitter, integers) and its one codec: CSV
# header, CSV and JSON-lines writers, CSV reader, all from one column list.
# Used by replay, decode, live, locate and calib.
add_library(vlp_rows STATIC impact_row_codec.cpp receiver_rows.cpp)
target_include_directories(vlp_rows PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(vlp_rows PUBLIC vlp_core vlp_common)
