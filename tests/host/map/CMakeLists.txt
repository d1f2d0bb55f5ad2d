# host/map: the live map's events and docs/live-map.md against the field
# tables (gtest); the server over HTTP (Python urllib) and the page in a real
# browser (Debian's chromium, headless, through tests/support/chromium_cdp.py),
# both on a recorded run that `map_recording` writes.
if(NOT TARGET vlp_map)
  return()
endif()
vlp_add_gtest(map_tests SOURCES map_events_test.cpp LIBS vlp_map)
target_compile_definitions(map_tests PRIVATE VLP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(map_recording make_recording.cpp ${PROJECT_SOURCE_DIR}/tests/host/live/live_test_data.cpp)
target_link_libraries(map_recording PRIVATE vlp_live vlp_test_support GTest::gtest)

if(TARGET vlp AND TARGET vlp_live_command AND TARGET vlp_decode_command)
  add_test(NAME map_http
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/map_http_test.py $<TARGET_FILE:vlp>
                   $<TARGET_FILE:map_recording> ${PROJECT_SOURCE_DIR}/docs/live-map.md)
  add_test(NAME map_browser
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/map_browser_test.py $<TARGET_FILE:vlp>
                   $<TARGET_FILE:map_recording> ${CMAKE_CURRENT_BINARY_DIR}/map_browser)
  set_tests_properties(map_http map_browser PROPERTIES TIMEOUT 180)
endif()
