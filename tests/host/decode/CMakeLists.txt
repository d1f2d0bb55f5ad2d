# host/decode: the CAN decoder's loss accounting (sequence gaps, duplicates,
# classic config loss) and the candump parser, on firmware-ordered streams.
vlp_add_gtest(decode_tests SOURCES can_accounting_test.cpp candump_test.cpp LIBS vlp_decode)
