vlp_add_gtest(mavlink_tests SOURCES mavlink_test.cpp fields_doc_test.cpp sink_test.cpp LIBS vlp_mavlink vlp_mavlink_c util)
# docs/mavlink.md against SentFields(), with the rows tests' markdown table reader.
target_compile_definitions(mavlink_tests PRIVATE VLP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(mavlink_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/host/rows)
add_dependencies(mavlink_tests vlp_mavlink_headers)

# `vlp live --mavlink` end to end, pymavlink receiving: a recorded run
# (make_mavlink_recording, the live tests' frame writers) paced through a FIFO.
if(TARGET vlp AND TARGET vlp_live_command)
  add_executable(make_mavlink_recording make_recording.cpp ${PROJECT_SOURCE_DIR}/tests/host/live/live_test_data.cpp)
  target_include_directories(make_mavlink_recording PRIVATE ${PROJECT_SOURCE_DIR}/tests/host/live)
  target_link_libraries(make_mavlink_recording PRIVATE vlp_live vlp_test_support GTest::gtest)
  add_test(NAME mavlink_live_test
           COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/mavlink_live_test.py
                   --vlp $<TARGET_FILE:vlp> --make-recording $<TARGET_FILE:make_mavlink_recording>
                   --work ${CMAKE_CURRENT_BINARY_DIR}/live_test)
  set_tests_properties(mavlink_live_test PROPERTIES TIMEOUT 120)
endif()
