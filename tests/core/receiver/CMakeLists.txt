vlp_add_gtest(core_receiver_tests SOURCES receiver_test.cpp LIBS vlp_core)

# The flag bits of measurement.h against docs/impact-rows.md and the DBC's
# value tables (cantools).
add_test(NAME core_flags_doc_check
         COMMAND ${PROJECT_SOURCE_DIR}/.venv/bin/python ${CMAKE_CURRENT_SOURCE_DIR}/flags_doc_check.py
                 ${PROJECT_SOURCE_DIR})

# Detection at a stated false-alarm rate (white noise through the receiver).
vlp_add_gtest(core_detection_tests SOURCES detection_test.cpp LIBS vlp_core)

# The interference test: its tables, its false-alarm rate, a second tone.
vlp_add_gtest(core_interference_tests SOURCES interference_test.cpp LIBS vlp_core vlp_reference)
