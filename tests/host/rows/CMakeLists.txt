# host/rows: the impact-row codec and docs/impact-rows.md against it; JSON
# lines checked by Python's json module against the CSV of the same replay.
vlp_add_gtest(rows_tests SOURCES impact_row_codec_test.cpp LIBS vlp_rows)
target_compile_definitions(rows_tests PRIVATE VLP_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(TARGET vlp AND TARGET vlp_replay_command)
  add_test(NAME rows_jsonl_equals_csv
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/jsonl_equals_csv.py $<TARGET_FILE:vlp>
                   ${PROJECT_SOURCE_DIR}/tests/data/replay/golden_3emitters.wav
                   ${PROJECT_SOURCE_DIR}/tests/data/replay/golden_3emitters.toml)
endif()
