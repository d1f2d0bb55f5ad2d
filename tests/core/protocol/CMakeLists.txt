vlp_add_gtest(protocol_tests SOURCES crc16_test.cpp cobs_test.cpp frame_test.cpp can_mapping_test.cpp
              LIBS vlp_core)
# The host side of the protocol: `vlp decode`'s stream decoders and CSV.
vlp_add_gtest(protocol_decode_tests SOURCES decode_test.cpp LIBS vlp_decode)
